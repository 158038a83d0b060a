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
    Foam::segregationVelocity

Group
    grpSegregationClosures

Description
    Run-time selectable size dependence of the segregation velocity of a
    polydisperse granular phase, in the pair form of
    core/include/seg/segregationVelocity.hpp:
    \f[
        \vec v_{s,a} = \frac{\dot\gamma}{c}\, |\vec g|
        (\sin\theta\, \vec e_f + \cos\theta\, \vec e_n)\,
        \frac{1}{M_q} \sum_b \phi_b\, k(\xi_a, \xi_b)
    \f]
    with an antisymmetric pair kernel \f$k(\xi_a, \xi_b) = -k(\xi_b,
    \xi_a)\f$ and the mixture moment \f$M_q = \sum_b \phi_b \xi_b^q\f$ of
    the model's order q. The net flux \f$\sum_a \phi_a \vec v_{s,a}\f$
    vanishes for any weights, and a scheme that exchanges volume pair by
    pair conserves every size class exactly.

    Types (the formulas live in the core):
    \table
        Type      | k(xi_a, xi_b)      | q  | size excess
        marks2012 | xi_a - xi_b        | 1  | xi_a/dbar - 1, dbar = M1/M0
        harmonic  | 1/xi_b - 1/xi_a    | -1 | 1 - dbar_h/xi_a, dbar_h = M0/M_-1
        logRatio  | ln xi_a - ln xi_b  | 0  | ln(xi_a/dbar_g)
    \endtable

Usage
    In the dqmomSegregation dictionary, either form:
    \verbatim
    segregationVelocity     harmonic;
    segregationVelocity     { type logRatio; }
    \endverbatim

    \table
        Property            | Description               | Type | Req'd | Dflt
        segregationVelocity | type name, or a dictionary with 'type' | word | no | marks2012
    \endtable

    Adding a type: a class derived from this one that sets model_ to its
    core closure (seg::SegregationVelocityModel), with TypeName and
    addToRunTimeSelectionTable, and its .C file in Make/files.

See also
    core/include/seg/segregationVelocity.hpp

References
    \verbatim
    Marks, B., Rognon, P., Einav, I. (2012). Grainsize dynamics of
        polydisperse granular segregation down inclined planes.
        Journal of Fluid Mechanics 690, 499-511.

    Schlick, C.P., Isner, A.B., Freireich, B.J., Fan, Y., Umbanhowar, P.B.,
        Ottino, J.M., Lueptow, R.M. (2016). A continuum approach for
        predicting segregation in flowing polydisperse granular materials.
        Journal of Fluid Mechanics 797, 95-109.

    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eqs. 7-10.
    \endverbatim

SourceFiles
    segregationVelocity.C
    newSegregationVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef segregationVelocity_H
#define segregationVelocity_H

#include "volFields.H"
#include "trackedDictionary.H"
#include "runTimeSelectionTables.H"

#include "seg/segregationVelocity.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class segregationVelocity Declaration
\*---------------------------------------------------------------------------*/

class segregationVelocity
{
protected:

    // Protected Data

        //- The closure of the core
        std::unique_ptr<seg::SegregationVelocityModel> model_;

        //- M_q of the cells and patches when q is not 0 or 1 (work field)
        std::unique_ptr<volScalarField> scaleMoment_;


public:

    //- Runtime type information
    TypeName("segregationVelocity");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            segregationVelocity,
            dictionary,
            (const trackedDictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the closure of the core
        explicit segregationVelocity
        (
            std::unique_ptr<seg::SegregationVelocityModel> model
        );


    // Selectors

        //- The type named by 'segregationVelocity' in dict (a word or a
        //  dictionary with 'type'; marks2012 when absent)
        static autoPtr<segregationVelocity> New(const trackedDictionary& dict);


    //- Destructor
    virtual ~segregationVelocity() = default;


    // Member Functions

        //- The closure's name
        word modelName() const { return model_->name(); }

        //- Antisymmetric pair kernel k(xi_a, xi_b)
        scalar pairKernel(const scalar xiA, const scalar xiB) const
        {
            return model_->pairKernel(xiA, xiB);
        }

        //- Order q of the mixture scale 1/M_q
        label scaleMomentOrder() const { return model_->scaleMomentOrder(); }

        //- M_q of the current weights and nodes, in the cells and on the
        //  patches: the moment field of that order when it is one of M0,
        //  M1, else computed into a work field
        const volScalarField& scaleMoment
        (
            const PtrList<volScalarField>& weights,
            const PtrList<volScalarField>& nodes,
            const PtrList<volScalarField>& moments
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
