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
    Foam::segregationDirections::gravity

Group
    grpSolversFunctionObjects

Description
    Segregation against gravity, in any geometry (Gray & Thornton 2005;
    Gray & Ancey 2011; Barker et al. 2021):
    \f[
        \vec a_s = -\vec g,
    \f]
    with \f$\vec g\f$ the gravity the grains feel: constant/g plus the
    acceleration of a chuteSlopeForce fvOption, or the entry gravity. On a
    planar chute its normal component is the chute mode's |g| cos(theta);
    its downslope component is reversed (large grains move upstream
    relative to the bulk, against gravity), which in a flow uniform along
    the chute has no effect.

Usage
    \verbatim
    segregationDirection    gravity;
    \endverbatim
    \table
        Property | Description                    | Type   | Req'd | Dflt
        gravity  | gravity override [m/s^2]       | vector | no | g + chuteSlopeForce
    \endtable

See also
    Foam::segregationDirection

SourceFiles
    gravitySegregationDirection.C

\*---------------------------------------------------------------------------*/

#ifndef gravitySegregationDirection_H
#define gravitySegregationDirection_H

#include "segregationDirection.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationDirections
{

/*---------------------------------------------------------------------------*\
                           Class gravity Declaration
\*---------------------------------------------------------------------------*/

class gravity
:
    public segregationDirection
{
    // Private Data

        //- a_s = -g [m/s^2]
        vector acceleration_;

        //- a_s & S_f, kept (geometry)
        std::unique_ptr<surfaceScalarField> areaFlux_;


public:

    //- Runtime type information
    TypeName("gravity");


    // Constructors

        gravity(const fvMesh& mesh, const trackedDictionary& dict);


    //- Destructor
    virtual ~gravity() = default;


    // Member Functions

        //- a_s & S_f, computed once (again if the mesh moves)
        virtual const surfaceScalarField& areaFlux();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationDirections
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
