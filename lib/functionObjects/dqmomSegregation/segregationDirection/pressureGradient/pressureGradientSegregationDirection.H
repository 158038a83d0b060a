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
    Foam::segregationDirections::pressureGradient

Group
    grpSolversFunctionObjects

Description
    Segregation against the pressure gradient, in any geometry:
    \f[
        \vec a_s = -\frac{\grad p}{\rho},
    \f]
    with interFoam's pressure p and mixture density rho, evaluated on the
    faces from the current step, \f$\vec a_s \cdot \vec S_f =
    -|\vec S_f|\, \partial_n p / \rho_f\f$ (snGrad: the snGradSchemes of
    the case, corrected on non-orthogonal meshes). In a bed at rest
    \f$\grad p = \rho \vec g\f$ and this is the gravity mode; in a uniform
    chute flow its normal component is the chute mode's |g| cos(theta) and
    it has no downslope component; where the bulk accelerates (a falling
    jet, the turning flowing layer of a drum, a heap's impact zone) it
    follows the lithostatic pressure the grains feel, which is what the
    segregation force on a large grain scales with (Guillard, Forterre &
    Pouliquen 2016; the pressure-driven percolation of Gray & Thornton
    2005). In free fall grad(p) -> 0 and the grains do not segregate.

Usage
    \verbatim
    segregationDirection    pressureGradient;
    \endverbatim
    \table
        Property | Description                        | Type | Req'd | Dflt
        p        | pressure field [Pa]                | word | no    | p
        rho      | mixture density field [kg/m^3]     | word | no    | rho
    \endtable

Note
    Pressure transients (the start from rest, a pressure wave) enter the
    segregation directly; interFoam's p of a closed domain is defined up
    to a constant, which the gradient does not see.

See also
    Foam::segregationDirection

SourceFiles
    pressureGradientSegregationDirection.C

\*---------------------------------------------------------------------------*/

#ifndef pressureGradientSegregationDirection_H
#define pressureGradientSegregationDirection_H

#include "segregationDirection.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace segregationDirections
{

/*---------------------------------------------------------------------------*\
                       Class pressureGradient Declaration
\*---------------------------------------------------------------------------*/

class pressureGradient
:
    public segregationDirection
{
    // Private Data

        word pName_;
        word rhoName_;

        //- a_s & S_f of the last call
        std::unique_ptr<surfaceScalarField> areaFlux_;


public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        pressureGradient(const fvMesh& mesh, const trackedDictionary& dict);


    //- Destructor
    virtual ~pressureGradient() = default;


    // Member Functions

        //- a_s & S_f of the current pressure
        virtual const surfaceScalarField& areaFlux();

        //- snGrad(<p>) and interpolate(<rho>)
        virtual List<Pair<word>> requiredSchemes() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace segregationDirections
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
