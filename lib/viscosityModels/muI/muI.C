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

\*---------------------------------------------------------------------------*/

#include "muI.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "Enum.H"

#include "rangedEntry.H"
#include "seg/errors.hpp"
#include "seg/numberText.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muI, 0);

    addToRunTimeSelectionTable
    (
        viscosityModel,
        muI,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::Enum<seg::FrictionLaw> frictionLawNames
({
    { seg::FrictionLaw::jop2006, "jop2006" },
    { seg::FrictionLaw::barkerGray2017Partial, "barkerGray2017Partial" },
});


// Dimensioned entry (units optional, checked if given) that must be > 0
Foam::scalar readPositive
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::dimensionSet& dims
)
{
    const Foam::dimensionedScalar value(key, dims, dict);

    if (!(value.value() > 0) || !std::isfinite(value.value()))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value.value()
            << " in dictionary " << dict.name()
            << " must be positive and finite" << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }

    return value.value();
}


// As readPositive, with a default for numerical knobs
Foam::scalar readPositiveOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::dimensionSet& dims,
    const Foam::scalar deflt
)
{
    if (!dict.found(key))
    {
        return deflt;
    }

    return readPositive(dict, key, dims);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::muI::readCoeffs
(
    const dictionary& viscosityProperties
)
{
    const dictionary& coeffs =
        viscosityProperties.optionalSubDict(typeName + "Coeffs");

    rhoBulk_ = readPositive(viscosityProperties, "rho", dimDensity);

    const word lawName = coeffs.get<word>("law");
    if (!frictionLawNames.found(lawName))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'law' = " << lawName << " in dictionary "
            << coeffs.name() << " is not one of "
            << flatOutput(frictionLawNames.names()) << nl
            << exit(FatalIOError);
    }
    const seg::FrictionLaw law = frictionLawNames[lawName];

    seg::MuIParameters params;
    params.muS = checkRanged(coeffs, "muS", readPositive(coeffs, "muS", dimless));
    params.mu2 = checkRanged(coeffs, "mu2", readPositive(coeffs, "mu2", dimless));
    params.I0 = checkRanged(coeffs, "I0", readPositive(coeffs, "I0", dimless));

    if (!(params.mu2 > params.muS))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'mu2' = " << params.mu2 << " in dictionary "
            << coeffs.name() << " must be greater than 'muS' = "
            << params.muS << " (mu(I) rises from mu_s to mu_2)" << nl
            << exit(FatalIOError);
    }

    rhoP_ = checkRanged(coeffs, "rhoP", readPositive(coeffs, "rhoP", dimDensity));
    d_ = checkRanged(coeffs, "d", readPositive(coeffs, "d", dimLength));
    // the bulk density is phi rhoP: the solid fraction's range
    // (rho 1e300 overflowed interFoam's pressure solve)
    try
    {
        seg::checkRange
        (
            "phi", rhoBulk_/rhoP_,
            "Entry 'rho' " + seg::numberText(rhoBulk_) + " (phase "
          + viscosityProperties.dictName() + ") over 'rhoP' "
          + seg::numberText(rhoP_) + ": the solid fraction"
        );
    }
    catch (const seg::InputError& err)
    {
        FatalIOErrorInFunction(viscosityProperties)
            << err.what() << " (dictionary " << viscosityProperties.name()
            << ")" << exit(FatalIOError);
    }
    pRef_ = checkRanged
    (
        coeffs, "pRef", dimensionedScalar("pRef", dimPressure, coeffs).value()
    );

    meanDiameterFieldGiven_ = coeffs.found("meanDiameterField");
    meanDiameterFieldName_ =
        coeffs.getOrDefault<word>("meanDiameterField", "dMean");
    coeffsName_ = coeffs.name();

    regularisation_.gammaDotMin = checkRanged
    (
        coeffs, "gammaDotMin",
        readPositiveOrDefault(coeffs, "gammaDotMin", inv(dimTime), 1e-3)
    );
    regularisation_.pMin = checkRanged
    (
        coeffs, "pMin", readPositiveOrDefault(coeffs, "pMin", dimPressure, 1e-2)
    );
    nuMax_ = readPositiveOrDefault(coeffs, "nuMax", dimViscosity, 1.0);
    regularisation_.etaMax = rhoBulk_*nuMax_;

    std::pair<double, double> wellPosed(0, 0);
    try
    {
        law_.reset(new seg::MuILaw(params, law));
        wellPosed = law_->wellPosedRange();
    }
    catch (const seg::InputError& err)
    {
        FatalIOErrorInFunction(coeffs)
            << "Invalid mu(I) coefficients in " << coeffs.name() << ": "
            << err.what() << nl
            << exit(FatalIOError);
    }

    Info<< "Selecting viscosityModel muI for " << name_ << " (phase "
        << viscosityProperties.dictName() << "): law "
        << frictionLawNames[law]
        << ", mu_s " << params.muS << ", mu_2 " << params.mu2
        << ", I0 " << params.I0 << nl
        << "    rho_p " << rhoP_ << " kg/m^3, rho_bulk " << rhoBulk_
        << " kg/m^3, d " << d_ << " m ("
        << (
               meanDiameterFieldName_ == "none"
             ? string("meanDiameterField none: throughout")
             : "or field '" + meanDiameterFieldName_
             + (meanDiameterFieldGiven_ ? "', required" : "' when registered")
           ).c_str() << "), pRef "
        << pRef_ << " Pa" << nl
        << "    regularisation: gammaDotMin "
        << regularisation_.gammaDotMin << " 1/s, pMin "
        << regularisation_.pMin << " Pa, nuMax " << nuMax_ << " m^2/s" << nl
        << "    well-posed (Barker et al. 2015) for "
        << wellPosed.first << " < I < " << wellPosed.second << endl;
}


inline Foam::scalar Foam::viscosityModels::muI::localDiameter
(
    const scalar fieldValue
) const
{
    // No grains (M0 = 0, e.g. in the air): the field carries no diameter;
    // a non-finite value throws (calcNu: FatalError)
    return seg::localMeanDiameter(fieldValue, d_);
}


inline Foam::scalar Foam::viscosityModels::muI::nuOf
(
    const scalar d,
    const scalar gammaDot,
    const scalar pg
) const
{
    return
        seg::effectiveViscosity
        (
            *law_, d, gammaDot, pg, rhoP_, regularisation_
        )/rhoBulk_;
}


void Foam::viscosityModels::muI::calcNu()
{
    const objectRegistry& db = U_.db();

    // Looked up at every correction: p and the mean diameter are registered
    // after this model is constructed (see the class description)
    const volScalarField* pPtr = db.findObject<volScalarField>("p");
    const volScalarField* dPtr =
        meanDiameterFieldName_ == "none"
      ? nullptr
      : db.findObject<volScalarField>(meanDiameterFieldName_);
    if (!dPtr && !diameterChecked_ && meanDiameterFieldName_ != "none")
    {
        checkDiameterSource(db);
    }

    if (pPtr && !pressureFound_)
    {
        Info<< "muI (" << name_ << "): granular pressure p - pRef from field "
            << pPtr->name() << endl;
    }
    pressureFound_ = (pPtr != nullptr);

    const diameterSource source =
        dPtr ? diameterSource::field : diameterSource::constant;
    if (source != diameterSource_)
    {
        if (dPtr)
        {
            Info<< "muI (" << name_ << "): mean diameter from field "
                << dPtr->name() << endl;
        }
        else
        {
            Info<< "muI (" << name_ << "): constant mean diameter d = "
                << d_ << " m" << endl;
        }
    }
    diameterSource_ = source;

    // Without p (only inside the mixture's constructor) p_g = pMin:
    // the free-surface value
    const scalar pgUnknown = regularisation_.pMin;

    const volScalarField gammaDot(strainRate());

    if
    (
        pPtr
     && U_.time().writeTime()
     && U_.time().timeIndex() != pressureCheckedIndex_
    )
    {
        pressureCheckedIndex_ = U_.time().timeIndex();
        checkGranularPressure(*pPtr);
    }

    try
    {
        scalarField& nuCells = nu_.primitiveFieldRef();
        forAll(nuCells, celli)
        {
            nuCells[celli] = nuOf
            (
                localDiameter(dPtr ? (*dPtr)[celli] : d_),
                gammaDot[celli],
                pPtr ? (*pPtr)[celli] - pRef_ : pgUnknown
            );
        }

        // Each patch from its own state: the wall value sets the wall
        // shear stress
        volScalarField::Boundary& nuBf = nu_.boundaryFieldRef();
        forAll(nuBf, patchi)
        {
            fvPatchScalarField& nuPatch = nuBf[patchi];
            const scalarField& gammaDotPatch =
                gammaDot.boundaryField()[patchi];

            forAll(nuPatch, facei)
            {
                nuPatch[facei] = nuOf
                (
                    localDiameter
                    (
                        dPtr ? dPtr->boundaryField()[patchi][facei] : d_
                    ),
                    gammaDotPatch[facei],
                    pPtr
                  ? pPtr->boundaryField()[patchi][facei] - pRef_
                  : pgUnknown
                );
            }
        }
    }
    catch (const seg::InputError& err)
    {
        FatalErrorInFunction
            << "muI viscosity (" << name_ << "): " << err.what() << nl
            << "    (diameter from "
            << (dPtr ? dPtr->name() : word("the constant d")) << ")" << nl
            << exit(FatalError);
    }
}


void Foam::viscosityModels::muI::checkGranularPressure
(
    const volScalarField& p
) const
{
    const volScalarField* alphaPtr =
        U_.db().findObject<volScalarField>(alphaName_);
    if (!alphaPtr)
    {
        return;
    }
    const volScalarField& alpha = *alphaPtr;
    label bed = 0, below = 0;
    scalar lowest = GREAT;
    forAll(alpha, celli)
    {
        if (alpha[celli] > 0.5)
        {
            ++bed;
            const scalar pg = p[celli] - pRef_;
            if (pg < 0)
            {
                ++below;
            }
            lowest = min(lowest, pg);
        }
    }
    reduce(bed, sumOp<label>());
    reduce(below, sumOp<label>());
    reduce(lowest, minOp<scalar>());
    // 5 %: the rolling drum's free-surface cells below pRef are 0.1 %, a
    // coupling that has not converged puts 40-70 % of the bed there
    if (bed > 0 && below > 0.05*bed)
    {
        WarningInFunction
            << "muI viscosity (" << name_ << ") at t = "
            << U_.time().timeName() << " s: " << 100.0*below/bed
            << " % of the cells of " << alphaName_ << " > 0.5 have p - pRef"
            << " < 0 (lowest " << lowest << " Pa, pRef " << pRef_ << " Pa):"
            << " mu(I) gives them no friction (p_r = pMin). In a bed p is the"
            << " overburden, so there it is no granular pressure; known"
            << " causes: a pressure-velocity coupling that has not converged"
            << " (interFoam's momentumPredictor with a bed held at nuMax; try"
            << " 'momentumPredictor no'), a transient such as an impulsive"
            << " start, or a pRef that is not the ambient pressure. Or the"
            << " cells are no bed: grains in free fall (a jet from an inlet,"
            << " a surge) carry about the ambient pressure, and no friction"
            << " is right there. Which it is, this check does not know"
            << endl;
    }
}


void Foam::viscosityModels::muI::checkDiameterSource
(
    const objectRegistry& db
)
{
    // Inside the mixture's constructor (before the time loop) no function
    // object exists yet: checked at the first correction of the loop
    const Time& runTime = U_.time();
    if (runTime.timeIndex() <= runTime.startTimeIndex())
    {
        return;
    }
    diameterChecked_ = true;

    wordList candidates;
    for (const word& field : db.sortedNames<volScalarField>())
    {
        if (field.find("dMean") == 0) candidates.append(field);
    }
    if (!meanDiameterFieldGiven_ && candidates.empty())
    {
        // The default: no mean diameter field in this case, the constant d
        return;
    }

    FatalErrorInFunction
        << "muI viscosity (" << name_ << "): "
        << (
               meanDiameterFieldGiven_
             ? "entry 'meanDiameterField' " + meanDiameterFieldName_
             : "no entry 'meanDiameterField', and its default dMean"
           ).c_str()
        << " in " << coeffsName_ << ": no volScalarField '"
        << meanDiameterFieldName_ << "' registered at the first time step"
        << " (mean diameter fields registered: " << candidates << "); expected"
        << " the mean diameter field of a dqmomSegregation function object"
        << " (dMean, or dMean.<fieldGroup>), or 'meanDiameterField none;'"
        << " for the constant d = " << d_ << " m" << exit(FatalError);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muI::muI
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    law_(),
    rhoBulk_(0),
    rhoP_(0),
    d_(0),
    pRef_(0),
    meanDiameterFieldName_(),
    meanDiameterFieldGiven_(false),
    coeffsName_(),
    diameterChecked_(false),
    regularisation_(),
    nuMax_(0),
    diameterSource_(diameterSource::none),
    pressureFound_(false),
    alphaName_("alpha." + viscosityProperties.dictName()),
    pressureCheckedIndex_(-1),
    nu_
    (
        IOobject
        (
            name,
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimViscosity, Zero),
        calculatedFvPatchScalarField::typeName
    )
{
    readCoeffs(viscosityProperties);
    calcNu();
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

bool Foam::viscosityModels::muI::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    readCoeffs(viscosityProperties);

    return true;
}


// ************************************************************************* //
