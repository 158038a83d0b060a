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
    Foam::segregationDirection

Group
    grpSolversFunctionObjects

Description
    Run-time selectable direction and magnitude of the segregation
    acceleration \f$\vec a_s\f$ in the segregation velocity
    \f[
        \vec v_{s,a} = \frac{\dot\gamma}{c}\, k(\xi_a, M)\, \vec a_s
    \f]
    (k: the segregationVelocity closure, e.g. xi_a/M_1 - 1 for marks2012):
    large grains move along \f$\vec a_s\f$, small ones against it. Types:
    \table
        Type             | a_s                                | Geometry
        chute            | |g| (sin(theta) e_f + cos(theta) e_n) | planar chute (the paper's Eqs. 7-8)
        gravity          | -g                                 | any
        pressureGradient | -grad(p)/rho                       | any
    \endtable
    The model gives the face values \f$\vec a_s \cdot \vec S_f\f$ the
    segregation flux needs. Only chute knows a base (normal, flow
    direction): the layer statistics need it.

    Why these: the paper's form reflects gravity in the base, which needs a
    global base. Gray & Thornton (2005) derive the percolation from the
    lithostatic pressure, which in a shallow flow is the gravity normal to
    the base; written without a base it is segregation against gravity,
    the form Barker et al. (2021) couple with mu(I) in OpenFOAM and use in
    drums. Guillard, Forterre & Pouliquen (2016) measured that the
    segregation force on a large grain scales with the pressure gradient
    (and the shear-stress gradient), which in a dense flow is gravity
    minus the bulk acceleration: pressureGradient follows it, and differs
    from gravity where the bulk accelerates (a jet, the drum's flowing
    layer turning, an impact on a heap).

Usage
    In the dqmomSegregation dictionary (required: no silent default):
    \verbatim
    segregationDirection    gravity;
    \endverbatim
    \table
        Property             | Description                  | Type | Req'd | Dflt
        segregationDirection | chute, gravity or pressureGradient | word | yes | -
    \endtable

See also
    Foam::segregationDirections::chute
    Foam::segregationDirections::gravity
    Foam::segregationDirections::pressureGradient

References
    \verbatim
    Gray, J.M.N.T. & Thornton, A.R. (2005). A theory for particle size
        segregation in shallow granular free-surface flows. Proc. R. Soc. A
        461, 1447-1473.
    Gray, J.M.N.T. & Ancey, C. (2011). Multi-component particle-size
        segregation in shallow granular avalanches. J. Fluid Mech. 678,
        535-588.
    Guillard, F., Forterre, Y. & Pouliquen, O. (2016). Scaling laws for
        segregation forces in dense sheared granular flows. J. Fluid Mech.
        807, R1.
    Barker, T., Rauter, M., Maguire, E.S.F., Johnson, C.G. & Gray,
        J.M.N.T. (2021). Coupling rheology and segregation in granular
        flows. J. Fluid Mech. 909, A22.
    \endverbatim

SourceFiles
    segregationDirection.C

\*---------------------------------------------------------------------------*/

#ifndef segregationDirection_H
#define segregationDirection_H

#include "surfaceFields.H"
#include "Pair.H"
#include "trackedDictionary.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class chuteAxes;

/*---------------------------------------------------------------------------*\
                    Class segregationDirection Declaration
\*---------------------------------------------------------------------------*/

class segregationDirection
{
protected:

    // Protected Data

        const fvMesh& mesh_;


public:

    //- Runtime type information
    TypeName("segregationDirection");

    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            segregationDirection,
            dictionary,
            (const fvMesh& mesh, const trackedDictionary& dict),
            (mesh, dict)
        );


    // Constructors

        explicit segregationDirection(const fvMesh& mesh);


    // Selectors

        //- The type named by the required entry 'segregationDirection'
        static autoPtr<segregationDirection> New
        (
            const fvMesh& mesh,
            const trackedDictionary& dict
        );


    //- Destructor
    virtual ~segregationDirection() = default;


    // Member Functions

        //- a_s & S_f [m^3/s^2] of the current state (called once per
        //  population-balance step)
        virtual const surfaceScalarField& areaFlux() = 0;

        //- The chute's axes (base normal, flow direction), or nullptr in
        //  a geometry-free mode
        virtual const chuteAxes* axes() const { return nullptr; }

        //- The fvSchemes entries areaFlux() looks up: (group, keyword)
        //  pairs, for the start-up check (none: geometry only)
        virtual List<Pair<word>> requiredSchemes() const
        {
            return List<Pair<word>>();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
