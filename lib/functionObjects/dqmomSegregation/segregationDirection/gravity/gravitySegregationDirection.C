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

#include "gravitySegregationDirection.H"
#include "chuteAxes.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationDirections
{
    defineTypeNameAndDebug(gravity, 0);
    addToRunTimeSelectionTable(segregationDirection, gravity, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationDirections::gravity::gravity
(
    const fvMesh& mesh,
    const trackedDictionary& dict
)
:
    segregationDirection(mesh),
    acceleration_(Zero)
{
    vector g0(Zero);
    const fv::chuteSlopeForce* slope = nullptr;
    acceleration_ = -chuteAxes::readGravity(mesh, dict, g0, slope);
    if (!(mag(acceleration_) > 0))
    {
        FatalIOErrorInFunction(dict)
            << "segregationDirection gravity: gravity is zero (constant/g"
            << " or the entry 'gravity'), expected a non-zero gravity"
            << exit(FatalIOError);
    }
    Info<< "    segregationDirection gravity: a_s = -g = " << acceleration_
        << " m/s^2" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::surfaceScalarField&
Foam::segregationDirections::gravity::areaFlux()
{
    if (!areaFlux_ || mesh_.moving())
    {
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
                dimensionedVector("as", dimAcceleration, acceleration_)
              & mesh_.Sf()
            )
        );
    }
    return *areaFlux_;
}


// ************************************************************************* //
