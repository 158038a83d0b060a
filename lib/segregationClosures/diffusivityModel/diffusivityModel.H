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
    Foam::diffusivityModel

Group
    grpSegregationClosures

Description
    Run-time selectable diffusivity D [m^2/s] of the remixing flux
    \f$-D \grad \phi_a\f$ (the paper's Eq. 11), the same for every size
    (which keeps the DQMOM sources of Eq. 18 those of a size-independent
    diffusivity). Types (formulas in core/include/seg/diffusivity.hpp):
    \table
        Type        | D
        constant    | D
        shearScaled | a gammaDot dMean^2 + D0
    \endtable

Usage
    In the dqmomSegregation dictionary, either form:
    \verbatim
    D                   1.2e-5;             // constant (the default type)

    diffusivityModel    shearScaled;        // coefficients at the top level
    a                   0.04;
    D0                  1e-8;

    diffusivityModel
    {
        type            shearScaled;
        a               0.04;
    }
    \endverbatim

    \table
        Property         | Description                      | Type | Req'd | Dflt
        diffusivityModel | type name, or a dictionary with 'type' | word | no | constant
    \endtable

See also
    Foam::diffusivityModels::constant
    Foam::diffusivityModels::shearScaled

References
    \verbatim
    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eq. 11.
    \endverbatim

SourceFiles
    diffusivityModel.C
    newDiffusivityModel.C

\*---------------------------------------------------------------------------*/

#ifndef diffusivityModel_H
#define diffusivityModel_H

#include "volFields.H"
#include "trackedDictionary.H"
#include "runTimeSelectionTables.H"

#include "seg/diffusivity.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class diffusivityModel Declaration
\*---------------------------------------------------------------------------*/

class diffusivityModel
{
protected:

    // Protected Data

        //- The closure of the core
        std::unique_ptr<seg::Diffusivity> model_;


public:

    //- Runtime type information
    TypeName("diffusivityModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            diffusivityModel,
            dictionary,
            (const trackedDictionary& dict),
            (dict)
        );


    // Static Member Functions

    // Constructors

        //- Construct from the closure of the core
        explicit diffusivityModel(const seg::Diffusivity& model);


    // Selectors

        //- The type named by 'diffusivityModel' in dict (constant when
        //  absent); coefficients from its dictionary, or from dict
        static autoPtr<diffusivityModel> New(const trackedDictionary& dict);


    //- Destructor
    virtual ~diffusivityModel() = default;


    // Member Functions

        //- D = 0 everywhere
        bool isZero() const { return model_->isZero(); }

        //- D independent of the flow and the sizes
        bool uniform() const { return !model_->isShearScaled(); }

        //- D [m^2/s] of a uniform model
        scalar value() const { return model_->coefficient(); }

        //- D [m^2/s] in the cells and on the patches
        tmp<volScalarField> field
        (
            const volScalarField& gammaDot,
            const volScalarField& dMean
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
