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

#include "shearRate.H"
#include "fvc.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volScalarField& Foam::shearRate::update(const volVectorField& U)
{
    const fvMesh& mesh = U.mesh();

    if (!gammaDot_)
    {
        gammaDot_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "dqmomGammaDot",
                    mesh.time().timeName(),
                    mesh,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh,
                dimensionedScalar(dimless/dimTime, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
    volScalarField& gammaDot = *gammaDot_;

    // sqrt(2 S:S) = sqrt(2) ||S|| (Eq. 9), cell by cell from the velocity
    // gradient: no temporary symmetric-tensor fields
    const tmp<volTensorField> tgradU(fvc::grad(U));
    const volTensorField& gradU = tgradU();

    const scalar sqrt2 = sqrt(2.0);

    scalarField& gc = gammaDot.primitiveFieldRef();
    const tensorField& Gc = gradU.primitiveField();
    forAll(gc, celli)
    {
        gc[celli] = sqrt2*mag(symm(Gc[celli]));
    }

    volScalarField::Boundary& gb = gammaDot.boundaryFieldRef();
    forAll(gb, patchi)
    {
        scalarField& gp = gb[patchi];
        const tensorField& Gp = gradU.boundaryField()[patchi];
        forAll(gp, facei)
        {
            gp[facei] = sqrt2*mag(symm(Gp[facei]));
        }
    }

    return gammaDot;
}


// ************************************************************************* //
