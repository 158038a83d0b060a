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

Class
    Foam::transportIntervalAccumulator

Group
    grpSolversFunctionObjects

Description
    The flow time steps accumulated for one population-balance step of
    dqmomSegregation with transportInterval N > 1: the phase fraction at
    the interval's start and the time integral of the phase flux, whose
    mean over the interval carries the step. With these the phase
    continuity of the interval holds as that of each of its steps (the
    alpha change telescopes).

SourceFiles
    transportIntervalAccumulator.C

\*---------------------------------------------------------------------------*/

#ifndef transportIntervalAccumulator_H
#define transportIntervalAccumulator_H

#include "volFields.H"
#include "surfaceFields.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class transportIntervalAccumulator Declaration
\*---------------------------------------------------------------------------*/

class transportIntervalAccumulator
{
    // Private Data

        //- Flow steps accumulated, and their total time [s]
        label steps_;
        scalar time_;

        //- Sum of alphaPhi deltaT over the interval [m^3]
        std::unique_ptr<surfaceScalarField> alphaPhiSum_;

        //- Phase fraction at the start of the interval
        std::unique_ptr<volScalarField> alphaStart_;


public:

    // Constructors

        transportIntervalAccumulator();


    // Member Functions

        label steps() const { return steps_; }
        scalar time() const { return time_; }

        //- Add a flow step: its start phase fraction (first step only),
        //  its phase flux and length
        void add
        (
            const volScalarField& alphaOld,
            const surfaceScalarField& alphaPhi,
            const dimensionedScalar& deltaT
        );

        //- Phase fraction at the interval's start
        const volScalarField& alphaStart() const { return *alphaStart_; }

        //- The mean phase flux over the interval (turns the sum into it)
        const surfaceScalarField& meanPhaseFlux();

        //- Start a new interval
        void clear();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
