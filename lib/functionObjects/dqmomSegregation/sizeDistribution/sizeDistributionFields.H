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
    Foam::sizeDistributionFields

Group
    grpSolversFunctionObjects

Description
    The fields of the population balance of dqmomSegregation: the
    transported weights \f$\phi_a\f$ and, for method dqmom, the weighted
    nodes \f$\sigma_a = \phi_a \xi_a\f$; the derived nodes \f$\xi_a\f$ [m]
    (fixed class diameters for method classes), moments
    \f$M_k = \sum_a \phi_a \xi_a^k\f$, k = 0..3 (Eq. 17) and the mean
    diameter dMean = M1/M0 [m] (Eq. 42), registered for the mu(I) model.

    Transported fields present at the start time are read with their own
    boundary conditions (restart); otherwise they start uniform at the
    inflow values with patch types from the phase fraction's: fixedValue
    (and derived) alpha patches get the inflow weights and weighted nodes,
    constraint patches (cyclic, processor, empty, symmetry) their own type,
    all others (walls, inletOutlet outlets and atmosphere) zero gradient.

    The node of a (nearly) vanished weight is the inflow node and dMean of
    a cell without grains the inflow mean, so that the derived state
    depends on the transported state only (restart).

SourceFiles
    sizeDistributionFields.C
    sizeDistributionFieldsRestart.C

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributionFields_H
#define sizeDistributionFields_H

#include "volFields.H"
#include "Enum.H"
#include "inflowDistribution.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class sizeDistributionFields Declaration
\*---------------------------------------------------------------------------*/

class sizeDistributionFields
{
public:

    //- Population balance method
    enum class methodType { dqmom, classes };

    static const Enum<methodType> methodTypeNames;

    //- The transported cell values of a step's start (restore)
    struct state
    {
        List<scalarField> weights;
        List<scalarField> sigmas;
    };

    //- Diagnostics of the current state over the cells
    struct bounds
    {
        scalar sumError;
        scalar wMin;
        scalar wMax;
        label nodesOutside;
    };


private:

    // Private Data

        const fvMesh& mesh_;

        //- Phase fraction (patch types of new fields)
        const volScalarField& alpha_;

        const methodType method_;

        const inflowDistribution& inflow_;

        //- Initialise missing transported fields from the PSD at a start
        //  time after the first (otherwise a FatalError)
        const bool initialiseMissing_;

        //- Transported weights, weighted nodes (dqmom), nodes [m]
        PtrList<volScalarField> weights_;
        PtrList<volScalarField> sigmas_;
        PtrList<volScalarField> nodes_;

        //- Moments M0..M3 [m^k] and the mean diameter M1/M0 [m]
        PtrList<volScalarField> moments_;
        std::unique_ptr<volScalarField> dMean_;


    // Private Member Functions

        //- Patch types of the transported fields, from those of alpha
        wordList transportedPatchTypes() const;

        //- A transported field: read at the start time if present, else
        //  uniform at the inflow value
        volScalarField* newTransportedField
        (
            const word& name,
            const dimensionSet& dims,
            const scalar inflowValue
        ) const;

        //- At a start time after the case's first time folder every
        //  transported field must be readable (a half-written restart
        //  folder otherwise corrupts the population balance silently):
        //  FatalError naming the missing fields and the folder, unless
        //  initialiseMissing_
        void checkRestartFields(const dictionary& dict) const;

        //- Create (or read) the fields
        void createFields();


public:

    // Constructors

        sizeDistributionFields
        (
            const fvMesh& mesh,
            const volScalarField& alpha,
            const methodType method,
            const inflowDistribution& inflow,
            const dictionary& dict
        );


    // Member Functions

        // Access

            label size() const { return weights_.size(); }
            bool withSigma() const { return method_ == methodType::dqmom; }
            const inflowDistribution& inflow() const { return inflow_; }

            PtrList<volScalarField>& weights() { return weights_; }
            PtrList<volScalarField>& sigmas() { return sigmas_; }
            const PtrList<volScalarField>& weights() const { return weights_; }
            const PtrList<volScalarField>& sigmas() const { return sigmas_; }
            const PtrList<volScalarField>& nodes() const { return nodes_; }
            const PtrList<volScalarField>& moments() const { return moments_; }
            const volScalarField& dMean() const { return *dMean_; }


        // Evaluation

            //- Nodes, moments and dMean from the transported fields
            void updateDerived();

            //- Boundary conditions of the transported fields
            void correctTransported();

            //- The transported cell values
            state store() const;

            //- Project each cell's weights (and sigmas) onto sum 1,
            //  keeping the nodes; the largest |sum - 1| corrected in
            //  granular cells (alpha >= alphaMin) and in the others
            void normalise
            (
                const scalarField& alpha,
                const scalar alphaMin,
                scalar& granularCorrection,
                scalar& emptyCellCorrection
            );

            //- Sum error, weight range and nodes outside the PSD range
            bounds check() const;

            //- FatalError if a field is not finite, after restoring the
            //  state and writing it under the time lastGoodTime
            void checkFinite(const state& good, const scalar lastGoodTime);


        // Output

            //- Write the transported and derived fields
            void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
