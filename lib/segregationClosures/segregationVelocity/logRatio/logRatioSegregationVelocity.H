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
    Foam::segregationVelocities::logRatio

Group
    grpSegregationClosures

Description
    Size excess ln(xi_a/dbar_g) with the volume-weighted geometric mean
    ln dbar_g = sum_b phi_b ln xi_b / M0 (the log form of Schlick et al.
    2016); pair kernel k = ln xi_a - ln xi_b, mixture scale 1/M0.

    The pair kernel and mixture scale are those of seg::LogRatioSegregationVelocity
    (core/include/seg/segregationVelocity.hpp).

Usage
    \verbatim
    segregationVelocity     logRatio;
    \endverbatim

See also
    Foam::segregationVelocity

References
    \verbatim
    Schlick, C.P., Isner, A.B., Freireich, B.J., Fan, Y., Umbanhowar, P.B.,
        Ottino, J.M., Lueptow, R.M. (2016). A continuum approach for
        predicting segregation in flowing polydisperse granular materials.
        Journal of Fluid Mechanics 797, 95-109.
    \endverbatim

SourceFiles
    logRatioSegregationVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef segregationVelocities_logRatio_H
#define segregationVelocities_logRatio_H

#include "segregationVelocity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationVelocities
{

/*---------------------------------------------------------------------------*\
                          Class logRatio Declaration
\*---------------------------------------------------------------------------*/

class logRatio
:
    public segregationVelocity
{
public:

    //- Runtime type information
    TypeName("logRatio");


    // Constructors

        //- Construct from the dictionary (no coefficients)
        explicit logRatio(const trackedDictionary& dict);


    //- Destructor
    virtual ~logRatio() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationVelocities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
