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
    Foam::segregationVelocities::harmonic

Group
    grpSegregationClosures

Description
    Size excess 1 - dbar_h/xi_a with the harmonic mean diameter dbar_h =
    M0/M_-1 (the form of Marks' polydisperse code); pair kernel
    k = 1/xi_b - 1/xi_a, mixture scale 1/M_-1.

    The pair kernel and mixture scale are those of seg::HarmonicSegregationVelocity
    (core/include/seg/segregationVelocity.hpp).

Usage
    \verbatim
    segregationVelocity     harmonic;
    \endverbatim

See also
    Foam::segregationVelocity

References
    \verbatim
    Marks, B., Rognon, P., Einav, I. (2012). Grainsize dynamics of
        polydisperse granular segregation down inclined planes.
        Journal of Fluid Mechanics 690, 499-511.
    \endverbatim

SourceFiles
    harmonicSegregationVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef segregationVelocities_harmonic_H
#define segregationVelocities_harmonic_H

#include "segregationVelocity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationVelocities
{

/*---------------------------------------------------------------------------*\
                          Class harmonic Declaration
\*---------------------------------------------------------------------------*/

class harmonic
:
    public segregationVelocity
{
public:

    //- Runtime type information
    TypeName("harmonic");


    // Constructors

        //- Construct from the dictionary (no coefficients)
        explicit harmonic(const trackedDictionary& dict);


    //- Destructor
    virtual ~harmonic() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationVelocities
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
