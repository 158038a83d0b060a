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
    Foam::chuteAxes

Group
    grpSolversFunctionObjects

Description
    Gravity and the axes of an inclined chute for the segregation velocity:
    the base normal \f$\vec e_n\f$ (up), the downslope direction
    \f$\vec e_f\f$, the slope angle \f$\theta\f$ and the gravity reflected
    in the base,
    \f[
        \vec a_s = |\vec g| (\sin\theta\, \vec e_f + \cos\theta\, \vec e_n),
    \f]
    the direction in which large grains move (up and downstream, Eq. 10).

    The gravity is constant/g plus the acceleration of a chuteSlopeForce
    fvOption (constant/g then normal to the base), or the entry gravity;
    the normal comes from constant/g with a chuteSlopeForce, or the entry
    normal; the flow direction is the downslope component of gravity, or
    the entry flowDirection.

Usage
    \table
        Property      | Description                    | Type   | Req'd | Dflt
        normal        | base normal, pointing up       | vector | without chuteSlopeForce |
        gravity       | gravity override [m/s^2]       | vector | no | g + chuteSlopeForce
        flowDirection | downslope direction            | vector | if theta = 0 |
    \endtable

References
    \verbatim
    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eqs. 7-10.
    \endverbatim

SourceFiles
    chuteAxes.C

\*---------------------------------------------------------------------------*/

#ifndef chuteAxes_H
#define chuteAxes_H

#include "trackedDictionary.H"
#include "surfaceFields.H"
#include "chuteSlopeForce.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class chuteAxes Declaration
\*---------------------------------------------------------------------------*/

class chuteAxes
{
    // Private Data

        const fvMesh& mesh_;

        //- Gravity (total, incl. chute slope force) [m/s^2]
        vector gravity_;

        //- Base normal (up) and downslope direction
        vector normal_;
        vector flowDirection_;

        //- a_s [m/s^2]
        vector segregationAcceleration_;

        //- a_s & S_f [m^3/s^2], kept (geometry)
        mutable std::unique_ptr<surfaceScalarField> areaFlux_;


    // Private Member Functions

        //- FatalIOError when the axes imply another angle than the
        //  chuteSlopeForce's (statedThetaDeg > 0) or 'normal' is not the
        //  normal of the base wall patch, explaining the convention
        void checkBaseNormal
        (
            const trackedDictionary& dict,
            const scalar statedThetaDeg,
            const scalar thetaDeg
        ) const;


public:

    // Static Member Functions

        //- The gravity the grains feel [m/s^2]: the entry 'gravity', else
        //  constant/g plus the acceleration of a chuteSlopeForce fvOption
        //  (g0: constant/g, slope: the fvOption or nullptr); logged
        static vector readGravity
        (
            const fvMesh& mesh,
            const trackedDictionary& dict,
            vector& g0,
            const fv::chuteSlopeForce*& slope
        );


    // Constructors

        //- Read from the function object's dictionary
        chuteAxes(const fvMesh& mesh, const trackedDictionary& dict);


    // Member Functions

        const vector& gravity() const { return gravity_; }
        const vector& normal() const { return normal_; }
        const vector& flowDirection() const { return flowDirection_; }

        //- a_s & S_f [m^3/s^2], computed once (again if the mesh moves)
        const surfaceScalarField& segregationAreaFlux() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
