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
    Foam::dqmomSourceTerms

Group
    grpSolversFunctionObjects

Description
    The DQMOM sources of the weights and weighted nodes (Eq. 18) in each
    granular cell (alpha >= alphaMin), phase-weighted:
    \f$\alpha c^\phi_a\f$, \f$\alpha c^\sigma_a\f$ from the nodes and
    \f$\chi_a = D \phi_a |\grad \xi_a|^2\f$ (Eq. 20), with the granular
    node gradients. The linear systems are those of the core:
    seg::dqmomSourcesTwoNode for two nodes, seg::DqmomSourceSolver for
    more; nodes closer than collapseTolerance (relative) are one node and
    get no source.

Usage
    \table
        Property          | Description                      | Type   | Req'd | Dflt
        collapseTolerance | relative node collapse, (0, 1)   | scalar | no    | 1e-6
    \endtable

References
    \verbatim
    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eqs. 15-20.
    \endverbatim

SourceFiles
    dqmomSourceTerms.C

\*---------------------------------------------------------------------------*/

#ifndef dqmomSourceTerms_H
#define dqmomSourceTerms_H

#include "trackedDictionary.H"
#include "volFields.H"

#include "seg/dqmomSources.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class dqmomSourceTerms Declaration
\*---------------------------------------------------------------------------*/

class dqmomSourceTerms
{
    // Private Data

        //- Number of nodes
        const label n_;

        //- Phase fraction of the cells with sources
        const scalar alphaMin_;

        //- Relative separation below which nodes are one
        scalar collapseTolerance_;

        //- Linear system of the sources (n > 2)
        std::unique_ptr<seg::DqmomSourceSolver> solver_;


public:

    // Constructors

        //- Read collapseTolerance from the function object's dictionary
        dqmomSourceTerms
        (
            const trackedDictionary& dict,
            const label nNodes,
            const scalar alphaMin
        );


    // Member Functions

        scalar collapseTolerance() const { return collapseTolerance_; }

        //- alpha c^phi_a, alpha c^sigma_a [1/s, m/s] of each cell; the
        //  diffusivity is the field D, or the number Duniform when D is
        //  null
        void compute
        (
            const volScalarField& alpha,
            const volScalarField* D,
            const scalar Duniform,
            const PtrList<volScalarField>& weights,
            const PtrList<volScalarField>& nodes,
            const PtrList<volVectorField>& nodeGradients,
            List<scalarField>& cPhi,
            List<scalarField>& cSigma
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
