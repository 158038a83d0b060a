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

#include "transportIntervalAccumulator.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::transportIntervalAccumulator::transportIntervalAccumulator()
:
    steps_(0),
    time_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::transportIntervalAccumulator::add
(
    const volScalarField& alphaOld,
    const surfaceScalarField& alphaPhi,
    const dimensionedScalar& deltaT
)
{
    if (steps_ == 0)
    {
        // Not registered: another instance keeps its own
        const fvMesh& mesh = alphaOld.mesh();
        auto io = [&mesh](const word& name)
        {
            return IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            );
        };
        alphaStart_.reset
        (
            new volScalarField(io("dqmomAlphaStart"), alphaOld)
        );
        alphaPhiSum_.reset
        (
            new surfaceScalarField(io("dqmomAlphaPhiSum"), alphaPhi*deltaT)
        );
    }
    else
    {
        const scalar dt = deltaT.value();
        surfaceScalarField& sum = *alphaPhiSum_;
        sum.primitiveFieldRef() += dt*alphaPhi.primitiveField();
        forAll(sum.boundaryField(), patchi)
        {
            sum.boundaryFieldRef()[patchi] +=
                dt*alphaPhi.boundaryField()[patchi];
        }
    }
    ++steps_;
    time_ += deltaT.value();
}


const Foam::surfaceScalarField&
Foam::transportIntervalAccumulator::meanPhaseFlux()
{
    surfaceScalarField& mean = *alphaPhiSum_;
    mean /= dimensionedScalar("intervalTime", dimTime, time_);
    return mean;
}


void Foam::transportIntervalAccumulator::clear()
{
    steps_ = 0;
    time_ = 0;
    alphaPhiSum_.reset();
    alphaStart_.reset();
}


// ************************************************************************* //
