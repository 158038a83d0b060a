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
    Foam::inflowDistribution

Group
    grpSolversFunctionObjects

Description
    The particle size distribution (PSD) of the inflow and initial state of
    dqmomSegregation: the sieve classes (diameters [m], volume fractions
    renormalised to 1) from a CSV file or an inline list, and the weights
    and nodes it gives the transported fields: for method dqmom the n-node
    Wheeler inversion of its moments M0..M(2n-1) (seg::wheeler), for
    method classes the classes themselves.

Usage
    \verbatim
    psdFile         "<constant>/psd.csv";   // diameter_mm,volume_fraction
    psd             ((1e-3 0.5) (2e-3 0.5)); // or inline, diameters in m
    \endverbatim

    \table
        Property | Description                      | Type     | Req'd | Dflt
        psdFile  | CSV diameter_mm,volume_fraction  | fileName | psdFile or psd |
        psd      | ((diameter_m fraction) ...)      | list     | psdFile or psd |
    \endtable

SourceFiles
    inflowDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef inflowDistribution_H
#define inflowDistribution_H

#include "trackedDictionary.H"
#include "dictionary.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class inflowDistribution Declaration
\*---------------------------------------------------------------------------*/

class inflowDistribution
{
    // Private Data

        //- The PSD [m] and its size range
        scalarList diameters_;
        scalarList fractions_;
        scalar dMin_;
        scalar dMax_;

        //- Inflow (and initial) weights and nodes [m]
        scalarList weights_;
        scalarList nodes_;


    // Private Member Functions

        //- Read the PSD (psdFile or psd) in metres
        void readPsd(const trackedDictionary& dict);

        //- The n-node quadrature of the PSD (Wheeler inversion)
        void setQuadrature(const trackedDictionary& dict, const label n);


public:

    // Constructors

        //- Read the PSD; quadrature: its quadrature by 'nodes' (1 to 5,
        //  default 2) nodes, else the classes themselves
        inflowDistribution
        (
            const trackedDictionary& dict,
            const bool quadrature
        );


    // Member Functions

        scalar dMin() const { return dMin_; }
        scalar dMax() const { return dMax_; }

        //- Number of transported weights
        label size() const { return weights_.size(); }

        const scalarList& weights() const { return weights_; }
        const scalarList& nodes() const { return nodes_; }

        //- Mean diameter M1/M0 of the inflow [m]
        scalar meanDiameter() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
