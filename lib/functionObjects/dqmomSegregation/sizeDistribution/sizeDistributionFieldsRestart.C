/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularSegregation authors
-------------------------------------------------------------------------------
License
    This file is part of granularSegregation, an add-on library for
    OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Description
    The start of the fields of sizeDistributionFields: which transported
    fields the start time has (the same on every processor), the first
    start with all of them or none, the restart check (at a start time
    after the case's first time folder every transported field must be
    readable there: a half-written time folder is an error naming the
    fields, unless 'initialiseMissing true;'), the check that no other
    instance registered the field names, and the transported fields' read
    or initialisation. Part of the sizeDistributionFields class; see
    sizeDistributionFields.H.

\*---------------------------------------------------------------------------*/

#include "sizeDistributionFields.H"
#include "inletOutletFvPatchFields.H"
#include "IStringStream.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::sizeDistributionFields::firstTime(const Time& runTime)
{
    scalar first = GREAT;
    for (const instant& t : runTime.times())
    {
        if (t.name() != runTime.constant())
        {
            first = min(first, t.value());
        }
    }
    return first;
}


bool Foam::sizeDistributionFields::firstStart(const Time& runTime)
{
    const scalar first = firstTime(runTime);
    return first == GREAT || runTime.value() <= first + 0.5*runTime.deltaTValue();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::sizeDistributionFields::presentEverywhere
(
    const trackedDictionary& dict,
    const word& name
) const
{
    const Time& runTime = mesh_.time();
    IOobject io(name, runTime.timeName(), mesh_, IOobject::MUST_READ);
    const bool here = io.typeHeaderOk<volScalarField>(true);
    const bool anywhere = returnReduce(here, orOp<bool>());
    const bool everywhere = returnReduce(here, andOp<bool>());
    if (anywhere && !everywhere)
    {
        // A processor reading a field another creates would take other
        // collectives: not a decision of one processor
        labelList without;
        List<bool> found(Pstream::nProcs(), false);
        found[Pstream::myProcNo()] = here;
        Pstream::gatherList(found);
        Pstream::scatterList(found);
        forAll(found, proci)
        {
            if (!found[proci]) without.append(proci);
        }
        FatalIOErrorInFunction(dict)
            << "Field " << name << " of time folder '" << runTime.timeName()
            << "' is readable on some processors only (missing or unreadable"
            << " in processor" << (without.size() == 1 ? " " : "s ")
            << without << "): decompose the case again (decomposePar"
            << " -fields) or remove it from every processor folder"
            << exit(FatalIOError);
    }
    return everywhere;
}


void Foam::sizeDistributionFields::checkNamesFree
(
    const trackedDictionary& dict
) const
{
    wordList names;
    for (label a = 0; a < inflow_.size(); ++a)
    {
        const word index(Foam::name(a + 1));
        names.append(fieldName("weight" + index, group_));
        if (withSigma()) names.append(fieldName("sigma" + index, group_));
        names.append(fieldName("node" + index, group_));
    }
    for (label k = 0; k < 4; ++k)
    {
        names.append(fieldName("M" + Foam::name(k), group_));
    }
    names.append(fieldName("dMean", group_));

    wordList taken;
    for (const word& name : names)
    {
        if (mesh_.foundObject<regIOobject>(name)) taken.append(name);
    }
    if (taken.size())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'fieldGroup' "
            << (group_.empty() ? word("(none)") : group_) << ": the field(s) "
            << taken << " are registered already (by another dqmomSegregation"
            << " instance, or another function object): give each instance"
            << " its own 'fieldGroup' (fieldGroup coarse; names the fields "
            << fieldName("weight1", "coarse") << ", "
            << fieldName("dMean", "coarse") << " ...)" << exit(FatalIOError);
    }
}


void Foam::sizeDistributionFields::checkRestartFields
(
    const trackedDictionary& dict
)
{
    const Time& runTime = mesh_.time();
    const scalar first = sizeDistributionFields::firstTime(runTime);
    const bool atFirst = sizeDistributionFields::firstStart(runTime);

    wordList names;
    for (label a = 0; a < inflow_.size(); ++a)
    {
        const word index(Foam::name(a + 1));
        names.append(fieldName("weight" + index, group_));
        if (withSigma())
        {
            names.append(fieldName("sigma" + index, group_));
        }
    }

    present_.clear();
    wordList missing;
    for (const word& name : names)
    {
        if (presentEverywhere(dict, name))
        {
            present_.insert(name);
        }
        else
        {
            missing.append(name);
        }
    }

    if (missing.empty())
    {
        return;
    }

    if (atFirst)
    {
        if (present_.empty())
        {
            return;
        }
        // A partial set: weights not summing to 1, nodes sigma/weight of
        // one field given and the other the PSD's
        FatalIOErrorInFunction(dict)
            << "Initial fields of time folder '" << runTime.timeName()
            << "': " << present_.sortedToc() << " given, "
            << missing << " missing. Expected all of "
            << names << " (the weights summing to 1"
            << (withSigma() ? ", the nodes sigma<a>/weight<a> within the PSD"
                " range" : "") << ") or none of them (all from the PSD)"
            << exit(FatalIOError);
    }

    if (initialiseMissing_)
    {
        // A weight cannot be made consistent with a given weighted node
        // (the weights sum to 1): only a sigma may be built from its weight
        wordList halfPairs;
        for (label a = 0; withSigma() && a < inflow_.size(); ++a)
        {
            const word index(Foam::name(a + 1));
            const word w(fieldName("weight" + index, group_));
            const word s(fieldName("sigma" + index, group_));
            if (!present_.found(w) && present_.found(s)) halfPairs.append(s);
        }
        if (halfPairs.size())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'initialiseMissing' true: time folder '"
                << runTime.timeName() << "' has " << halfPairs << " without"
                << " their weights: a weight cannot be built consistently"
                << " from its weighted node (the weights sum to 1). Restart"
                << " from a complete time or remove them too" << exit(FatalIOError);
        }
        WarningInFunction
            << "Time folder " << runTime.timeName() << " (not the first, "
            << first << "): " << missing << " missing or unreadable,"
            << " initialised from the PSD (initialiseMissing true; a sigma<a>"
            << " of a weight<a> read: weight<a> times the PSD's node)" << endl;
        return;
    }

    // An IOerror: functionObjectList turns a FatalError of a function
    // object's construction into a warning and runs on without it
    FatalIOErrorInFunction(dict)
        << "Restart from time folder '" << runTime.timeName()
        << "' (after the first time " << first << "): the field(s) "
        << missing << " are missing or unreadable (a half-written time"
        << " folder?). Restart from an earlier complete time, or set"
        << " 'initialiseMissing true;' in the function object to start them"
        << " from the PSD" << exit(FatalIOError);
}


Foam::volScalarField*
Foam::sizeDistributionFields::newTransportedField
(
    const word& name,
    const dimensionSet& dims,
    const scalar inflowValue,
    const volScalarField* weight,
    const scalar inflowNode
) const
{
    IOobject io
    (
        name,
        mesh_.time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );

    // (present_: the same on every processor, the constructors being
    // collective)
    if (present_.found(name))
    {
        Info<< "    reading " << name << " from time "
            << mesh_.time().timeName() << endl;
        return new volScalarField(io, mesh_);
    }

    io.readOpt() = IOobject::NO_READ;
    const wordList types(transportedPatchTypes());
    volScalarField* fieldPtr = new volScalarField
    (
        io,
        mesh_,
        dimensionedScalar(name, dims, inflowValue),
        types
    );

    // inletOutlet: the phase flux as phi, the inflow value as inletValue
    // (set as a number: to the last bit)
    const dictionary patchDict
    (
        IStringStream("phi " + phaseFluxName_ + "; inletValue uniform 0;")()
    );
    forAll(types, patchi)
    {
        if (types[patchi] != inletOutletFvPatchScalarField::typeName)
        {
            continue;
        }
        inletOutletFvPatchScalarField* pf = new inletOutletFvPatchScalarField
        (
            mesh_.boundary()[patchi], *fieldPtr, patchDict
        );
        pf->refValue() = inflowValue;
        fieldPtr->boundaryFieldRef().set(patchi, pf);
    }
    *fieldPtr == dimensionedScalar(name, dims, inflowValue);

    if (weight && present_.found(weight->name()))
    {
        // The weight's composition with the PSD's node (initialiseMissing)
        fieldPtr->primitiveFieldRef() = inflowNode*weight->primitiveField();
        fieldPtr->correctBoundaryConditions();
        Info<< "    " << name << " = " << weight->name() << " times the PSD's"
            << " node " << inflowNode << " m" << endl;
        return fieldPtr;
    }

    Info<< "    " << name << " initialised uniform " << inflowValue
        << " (the PSD's)" << endl;

    return fieldPtr;
}


// ************************************************************************* //
