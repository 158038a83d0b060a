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
    Foam::diffusivityModels::constant

Group
    grpSegregationClosures

Description
    A uniform diffusivity D [m^2/s] (the paper's Eq. 11; seg::Diffusivity::constant).

Usage
    \verbatim
    diffusivityModel    constant;       // optional: the default
    D                   1.2e-5;
    \endverbatim

    \table
        Property | Description                           | Type   | Req'd | Dflt
        D        | diffusivity [m^2/s], >= 0             | scalar | yes |
    \endtable

See also
    Foam::diffusivityModel

References
    \verbatim
    Utter, B., Behringer, R.P. (2004). Self-diffusion in dense granular
        shear flows. Physical Review E 69, 031308.

    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eq. 11.
    \endverbatim

SourceFiles
    constantDiffusivity.C

\*---------------------------------------------------------------------------*/

#ifndef diffusivityModels_constant_H
#define diffusivityModels_constant_H

#include "diffusivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace diffusivityModels
{

/*---------------------------------------------------------------------------*\
                          Class constant Declaration
\*---------------------------------------------------------------------------*/

class constant
:
    public diffusivityModel
{
public:

    //- Runtime type information
    TypeName("constant");


    // Constructors

        explicit constant(const trackedDictionary& dict);


    //- Destructor
    virtual ~constant() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace diffusivityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
