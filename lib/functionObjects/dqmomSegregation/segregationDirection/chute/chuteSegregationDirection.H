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
    Foam::segregationDirections::chute

Group
    grpSolversFunctionObjects

Description
    The paper's segregation direction on a planar chute (Eqs. 7-8): gravity
    reflected in the base,
    \f[
        \vec a_s = |\vec g| (\sin\theta\, \vec e_f + \cos\theta\, \vec e_n),
    \f]
    large grains moving up and downstream. The base normal, the flow
    direction and the angle come from chuteAxes (its entries: normal,
    gravity, flowDirection), which also checks the normal against the base
    wall patch and a chuteSlopeForce's angle. The layer statistics need
    this mode.

Usage
    \verbatim
    segregationDirection    chute;
    normal                  (0 0 1);    // without a chuteSlopeForce
    \endverbatim
    The entries: chuteAxes.H.

See also
    Foam::segregationDirection
    Foam::chuteAxes

SourceFiles
    chuteSegregationDirection.C

\*---------------------------------------------------------------------------*/

#ifndef chuteSegregationDirection_H
#define chuteSegregationDirection_H

#include "segregationDirection.H"
#include "chuteAxes.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationDirections
{

/*---------------------------------------------------------------------------*\
                            Class chute Declaration
\*---------------------------------------------------------------------------*/

class chute
:
    public segregationDirection
{
    // Private Data

        chuteAxes axes_;


public:

    //- Runtime type information
    TypeName("chute");


    // Constructors

        chute(const fvMesh& mesh, const trackedDictionary& dict);


    //- Destructor
    virtual ~chute() = default;


    // Member Functions

        //- a_s & S_f, geometry: computed once (again if the mesh moves)
        virtual const surfaceScalarField& areaFlux()
        {
            return axes_.segregationAreaFlux();
        }

        virtual const chuteAxes* axes() const { return &axes_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationDirections
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
