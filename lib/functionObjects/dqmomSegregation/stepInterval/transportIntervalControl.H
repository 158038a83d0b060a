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
    Foam::transportIntervalControl

Group
    grpSolversFunctionObjects

Description
    How many flow time steps one population-balance step of
    dqmomSegregation spans: a fixed number N (transportInterval N; N = 1 is
    the paper's scheme, a step with every flow step), or chosen from the
    population balance's own time scale (transportInterval auto).

    One population-balance step of length T is first order in T: its
    explicit segregation (explicit Euler, sub-cycled for stability only)
    and its implicit diffusion (implicit Euler) each make a relative error
    of about half their Courant number over the step, the segregation
    Courant number Co (the largest fraction of a node's content of a cell
    that leaves it by segregation in the step) and the diffusion number
    \f[
        Di = T \max_c \frac{D_c}{2 V_c} \sum_f |\vec S_f| \Delta_f,
    \f]
    (\f$\Delta_f\f$ the face's delta coefficient; D T/dz^2 on a column of
    cells of height dz), both summed over granular cells (alpha >
    alphaMin). Between steps mu(I) sees the dMean of the last step: its
    lag is the relative change
    \f[
        L = \max_{c,\ \alpha_c \ge 1/2} |d_c^{new} - d_c^{old}|/d_c^{old}
    \f]
    of the step. Co, Di and L grow linearly with T. With auto, each step
    measures Co + Di and L (from quantities the step computes anyway plus
    one cell loop) and sets the time budget of the next one
    \f[
        T_{next} = \min\left(
            \frac{maxIntervalCo}{(Co + Di)/T},\
            \frac{maxDMeanLag}{L/T},\
            2\, T_{budget}
        \right),
    \f]
    the factor 2 keeping the budget from growing faster than doubling
    (a flow starting from rest has no segregation to measure yet); the
    first step after a start from the first time takes one flow step. The
    next step is taken after the longest run of flow steps that stays
    within T_next, and at most maxTransportInterval flow steps; as with
    any N it is also taken at write times, before the layer output and at
    the end time. All measures are global (reduced), so every rank
    decides alike.

    The defaults come from the shipped cases against N = 1
    (benchmarks/dqmom/interval_auto.py, README): maxIntervalCo 0.5 keeps
    every layer M1 of the 0.5 mm periodic column and chute within about
    0.015 % (1: 0.05 %). On the chute, whose bed develops downstream under
    mu(I) fed by dMean, the difference grows with the lag of dMean instead
    (about 0.01 % per flow step of lag: 0.2 % at 20 steps): maxDMeanLag
    1e-3, the flow seeing dMean within 0.1 %, keeps it at about 0.05 %.

    The budget is kept in the function object's state
    (<time>/uniform/functionObjects/functionObjectProperties, as 17-digit
    text) at write times, so a restart makes the decisions of the
    uninterrupted run. A restart without it (a time written with a fixed
    N) starts the budget again from one flow step.

Usage
    \verbatim
    transportInterval       auto;
    maxIntervalCo           0.5;
    maxDMeanLag             1e-3;
    maxTransportInterval    20;
    \endverbatim

    \table
        Property          | Description                              | Type   | Req'd | Dflt
        transportInterval | auto, or flow time steps N >= 1 per population-balance step | word/label | no | 1
        maxIntervalCo     | auto: bound on Co + Di of one step, (0, 1] | scalar | no | 0.5
        maxDMeanLag       | auto: bound on the relative dMean change of one step, (0, 0.1] | scalar | no | 1e-3
        maxTransportInterval | auto: most flow steps per step, >= 1  | label  | no    | 20
    \endtable

Note
    The phase continuity of a step of several flow steps holds exactly
    (transportIntervalAccumulator). The bulk transport's Courant number is
    not part of the budget: the bulk transport is implicit, and on the
    shipped chutes the layers do not change with it (docs/performance.md, the
    transportInterval table); maxTransportInterval bounds it.

SourceFiles
    transportIntervalControl.C

\*---------------------------------------------------------------------------*/

#ifndef transportIntervalControl_H
#define transportIntervalControl_H

#include "volFields.H"
#include "transportIntervalAccumulator.H"
#include "trackedDictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class transportIntervalControl Declaration
\*---------------------------------------------------------------------------*/

class transportIntervalControl
{
    // Private Data

        //- transportInterval auto
        bool adaptive_;

        //- Flow steps per population-balance step (fixed N), or the most
        //  of them (auto)
        label maxSteps_;

        //- auto: bounds on Co + Di and on the dMean lag of one step
        scalar maxCo_;
        scalar maxLag_;

        //- auto: time budget of the next step [s] (0: one flow step)
        scalar budget_;

        //- auto: the last step's measures, for the log
        scalar lastCo_;
        scalar lastDi_;
        scalar lastLag_;

        //- Per cell sum_f |S_f| deltaCoeff_f/(2 V) [1/m^2], on first use
        scalarField diffusionGeometry_;


    // Private Member Functions

        //- The diffusion number D T max(...) over granular cells
        scalar diffusionNumber
        (
            const fvMesh& mesh,
            const volScalarField& alpha,
            const scalar alphaMin,
            const volScalarField* DPtr,
            const scalar D,
            const scalar T
        );


public:

    //- Name of the budget in the function object's state
    static const word stateName;


    // Constructors

        //- Fixed N = 1
        transportIntervalControl();


    // Member Functions

        //- Read transportInterval and, for auto, its bounds (FatalIOError
        //  naming a bad entry); a warning for bounds given without auto
        void read(const trackedDictionary& dict);

        //- transportInterval auto
        bool adaptive() const { return adaptive_; }

        //- A population-balance step with every flow step
        bool everyStep() const { return !adaptive_ && maxSteps_ == 1; }

        //- The most flow steps of a population-balance step (N, or auto's
        //  maxTransportInterval)
        label maxSteps() const { return maxSteps_; }

        //- Whether the pending interval is complete after its last flow
        //  step of deltaT (the forced steps aside)
        bool due(const transportIntervalAccumulator& pending, scalar deltaT)
            const;

        //- auto, after a population-balance step of T [s] with segregation
        //  Courant number Co: measure Di and the dMean lag, set the next
        //  budget. D: the diffusivity field (DPtr) or value (0: none).
        void update
        (
            const fvMesh& mesh,
            const volScalarField& alpha,
            const scalar alphaMin,
            const volScalarField* DPtr,
            const scalar D,
            const scalarField& dMeanOld,
            const scalarField& dMeanNew,
            const scalar Co,
            const scalar T
        );

        //- Budget from the function object's state, if it holds one
        void readState(const dictionary& state);

        //- Budget into the function object's state (auto only)
        void writeState(dictionary& state) const;

        //- The setting in words, for the start-up report
        string description() const;

        //- The last step's measures and the next budget, for the log
        string report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
