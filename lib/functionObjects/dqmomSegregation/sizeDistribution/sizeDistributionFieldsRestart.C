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
    The restart check of sizeDistributionFields: at a start time after the
    case's first time folder every transported field must be readable there
    (a half-written time folder is an error naming the fields), unless
    'initialiseMissing true;'. Part of the sizeDistributionFields class; see
    sizeDistributionFields.H.

\*---------------------------------------------------------------------------*/

#include "sizeDistributionFields.H"
#include "OFstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sizeDistributionFields::checkRestartFields
(
    const trackedDictionary& dict
) const
{
    const Time& runTime = mesh_.time();

    // The case's first time folder ('constant' excluded)
    scalar firstTime = GREAT;
    for (const instant& t : runTime.times())
    {
        if (t.name() != runTime.constant())
        {
            firstTime = min(firstTime, t.value());
        }
    }
    const bool firstStart =
        runTime.value() <= firstTime + 0.5*runTime.deltaTValue()
     || firstTime == GREAT;

    wordList names;
    for (label a = 0; a < inflow_.size(); ++a)
    {
        const word index(Foam::name(a + 1));
        names.append("weight" + index);
        if (withSigma())
        {
            names.append("sigma" + index);
        }
    }

    wordList missing;
    for (const word& name : names)
    {
        IOobject io(name, runTime.timeName(), mesh_, IOobject::MUST_READ);
        if (!returnReduce(io.typeHeaderOk<volScalarField>(true), andOp<bool>()))
        {
            missing.append(name);
        }
    }

    if (missing.empty() || firstStart)
    {
        return;
    }

    if (initialiseMissing_)
    {
        WarningInFunction
            << "Time folder " << runTime.timeName() << " (not the first, "
            << firstTime << "): " << missing << " missing or unreadable,"
            << " initialised from the PSD (initialiseMissing true)" << endl;
        return;
    }

    // An IOerror: functionObjectList turns a FatalError of a function
    // object's construction into a warning and runs on without it
    FatalIOErrorInFunction(dict)
        << "Restart from time folder '" << runTime.timeName()
        << "' (after the first time " << firstTime << "): the field(s) "
        << missing << " are missing or unreadable (a half-written time"
        << " folder?). Restart from an earlier complete time, or set"
        << " 'initialiseMissing true;' in the function object to start them"
        << " from the PSD" << exit(FatalIOError);
}


// ************************************************************************* //
