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

#include "diffusivityModel.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(diffusivityModel, 0);
    defineRunTimeSelectionTable(diffusivityModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::diffusivityModel::diffusivityModel(const seg::Diffusivity& model)
:
    model_(new seg::Diffusivity(model))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::diffusivityModel::field
(
    const volScalarField& gammaDot,
    const volScalarField& dMean
) const
{
    const fvMesh& mesh = gammaDot.mesh();

    tmp<volScalarField> tD
    (
        new volScalarField
        (
            IOobject
            (
                "dqmomD",
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedScalar("D", dimArea/dimTime, model_->coefficient())
        )
    );

    if (!uniform())
    {
        const seg::Diffusivity& D0 = *model_;
        volScalarField& D = tD.ref();
        forAll(D, celli)
        {
            D[celli] = D0(gammaDot[celli], dMean[celli]);
        }
        forAll(D.boundaryField(), patchi)
        {
            scalarField Dp(D.boundaryField()[patchi].size());
            const scalarField& gp = gammaDot.boundaryField()[patchi];
            const scalarField& dp = dMean.boundaryField()[patchi];
            forAll(Dp, facei)
            {
                Dp[facei] = D0(gp[facei], dp[facei]);
            }
            D.boundaryFieldRef()[patchi] == Dp;
        }
    }

    return tD;
}


// ************************************************************************* //
