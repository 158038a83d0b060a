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
    Foam::segregationVelocities::marks2012

Group
    grpSegregationClosures

Description
    The segregation velocity of Marks et al. (2012), the paper's Eqs. 7-10:
    size excess xi_a/dbar - 1 with dbar = M1/M0; pair kernel
    k = xi_a - xi_b, mixture scale 1/M1.

    The pair kernel and mixture scale are those of seg::Marks2012SegregationVelocity
    (core/include/seg/segregationVelocity.hpp).

Usage
    \verbatim
    segregationVelocity     marks2012;
    \endverbatim

See also
    Foam::segregationVelocity

References
    \verbatim
    Marks, B., Rognon, P., Einav, I. (2012). Grainsize dynamics of
        polydisperse granular segregation down inclined planes.
        Journal of Fluid Mechanics 690, 499-511.

    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eqs. 7-10.
    \endverbatim

SourceFiles
    marks2012SegregationVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef segregationVelocities_marks2012_H
#define segregationVelocities_marks2012_H

#include "segregationVelocity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationVelocities
{

/*---------------------------------------------------------------------------*\
                          Class marks2012 Declaration
\*---------------------------------------------------------------------------*/

class marks2012
:
    public segregationVelocity
{
public:

    //- Runtime type information
    TypeName("marks2012");


    // Constructors

        //- Construct from the dictionary (no coefficients)
        explicit marks2012(const trackedDictionary& dict);


    //- Destructor
    virtual ~marks2012() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationVelocities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
