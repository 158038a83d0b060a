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

#include "pressureGradientSegregationDirection.H"
#include "volFields.H"
#include "fvcSnGrad.H"
#include "surfaceInterpolate.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationDirections
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable
    (
        segregationDirection,
        pressureGradient,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationDirections::pressureGradient::pressureGradient
(
    const fvMesh& mesh,
    const trackedDictionary& dict
)
:
    segregationDirection(mesh),
    pName_(dict.getOrDefault<word>("p", "p")),
    rhoName_(dict.getOrDefault<word>("rho", "rho"))
{
    for (const word& name : {pName_, rhoName_})
    {
        if (!mesh_.foundObject<volScalarField>(name))
        {
            FatalIOErrorInFunction(dict)
                << "segregationDirection pressureGradient: no field '"
                << name << "' in the mesh database (interFoam registers p"
                << " and rho; entries 'p' and 'rho' name others)"
                << exit(FatalIOError);
        }
    }
    Info<< "    segregationDirection pressureGradient: a_s = -grad("
        << pName_ << ")/" << rhoName_ << " on the faces" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::surfaceScalarField&
Foam::segregationDirections::pressureGradient::areaFlux()
{
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    const volScalarField& rho = mesh_.lookupObject<volScalarField>(rhoName_);
    areaFlux_.reset
    (
        new surfaceScalarField
        (
            IOobject
            (
                "segregationAreaFlux",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
           -fvc::snGrad(p)*mesh_.magSf()/fvc::interpolate(rho)
        )
    );
    return *areaFlux_;
}


Foam::List<Foam::Pair<Foam::word>>
Foam::segregationDirections::pressureGradient::requiredSchemes() const
{
    List<Pair<word>> schemes(2);
    schemes[0] = Pair<word>("snGradSchemes", "snGrad(" + pName_ + ')');
    schemes[1] = Pair<word>("interpolationSchemes", "interpolate(" + rhoName_ + ')');
    return schemes;
}


// ************************************************************************* //
