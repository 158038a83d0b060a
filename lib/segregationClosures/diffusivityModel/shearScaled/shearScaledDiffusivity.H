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
    Foam::diffusivityModels::shearScaled

Group
    grpSegregationClosures

Description
    A diffusivity proportional to the shear rate and the square of the local
    mean diameter (Utter & Behringer 2004), with an optional floor
    (seg::Diffusivity::shearScaled):
    \f[
        D = a\, \dot\gamma\, \bar d^2 + D_0, \qquad \bar d = M_1/M_0
    \f]

Usage
    \verbatim
    diffusivityModel    shearScaled;
    a                   0.04;
    D0                  1e-8;           // optional floor
    \endverbatim

    \table
        Property | Description                           | Type   | Req'd | Dflt
        a        | coefficient [-], >= 0                 | scalar | yes |
        D0       | floor [m^2/s], >= 0                   | scalar | no  | 0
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
    shearScaledDiffusivity.C

\*---------------------------------------------------------------------------*/

#ifndef diffusivityModels_shearScaled_H
#define diffusivityModels_shearScaled_H

#include "diffusivityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace diffusivityModels
{

/*---------------------------------------------------------------------------*\
                          Class shearScaled Declaration
\*---------------------------------------------------------------------------*/

class shearScaled
:
    public diffusivityModel
{
public:

    //- Runtime type information
    TypeName("shearScaled");


    // Constructors

        explicit shearScaled(const trackedDictionary& dict);


    //- Destructor
    virtual ~shearScaled() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace diffusivityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
