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
    Foam::fv::chuteSlopeForce

Group
    grpFvOptionsSources

Description
    Downslope weight of a chute whose mesh is aligned with the base, as a
    density-weighted body force in the momentum equation:
    \f[
        (\rho - \rho_{ref})\, \vec a, \qquad
        \vec a = |\vec g| \tan(\theta)\, \vec e_f
    \f]
    with \f$\vec g\f$ from constant/g, which must be normal to the base,
    \f$(0\ 0\ -g\cos\theta)\f$, so that \f$|\vec g| \tan\theta = g\sin\theta\f$,
    and \f$\vec e_f\f$ the unit downslope direction.
    \f$\rho_{ref}\f$ (referenceDensity) is the density of the ambient
    fluid: on a real slope its weight is carried by the ambient pressure
    gradient along the slope, which a periodic p_rgh does not have. With
    referenceDensity equal to the air's density the air above a periodic
    bed is not accelerated without bound under a slip lid (with 0 it
    reached 28 m/s after 5 s and shrank the time step), while the bed feels
    (rho_b - rho_air) g sin(theta), its buoyant weight, as on a real slope.

    Why: with cyclic patches in the flow direction and gravity tilted in
    constant/g, interFoam puts the downslope weight into the gradient of
    p_rgh = p - rho g.x, which a periodic p_rgh cannot carry, and the bed
    does not move. With g normal to the base, p_rgh stays periodic and the
    downslope component is this source.

    The acceleration is public (acceleration()) for models that need the
    full gravity of the chute, g + a (e.g. the segregation velocity).

Usage
    In system/fvOptions (or constant/fvOptions):
    \verbatim
    chuteSlope
    {
        type            chuteSlopeForce;
        flowDirection   (1 0 0);
        theta           30;         // [deg]
        referenceDensity 1.225;     // [kg/m^3], the air's
    }
    \endverbatim

    Where the entries are:
    \table
        Property      | Description                         | Required | Default
        type          | chuteSlopeForce                     | yes |
        flowDirection | downslope direction (normalised)    | yes |
        theta         | inclination of the chute [deg], 0 < theta < 90 | yes |
        referenceDensity | ambient density rho_ref [kg/m^3], >= 0 | yes |
        gravity       | the real gravity's magnitude [m/s^2], checked against constant/g | no | 9.80665, 1 % tolerance
        fields        | velocity field(s)                   | no  | (U)
        active        | switch                              | no  | true
    \endtable

    The source acts on the whole mesh. constant/g not normal to
    flowDirection (|g.e_f| > 1e-6 |g|) is a FatalIOError, and so is a
    constant/g written for another angle: |g| must be gravity cos(theta),
    to 1e-6 with the entry 'gravity', to 1 % of Earth's standard gravity
    9.80665 m/s^2 without it (a theta 25 source on a constant/g of 30 deg
    would give a 25 deg chute under |g| = 9.37 m/s^2).

SourceFiles
    chuteSlopeForce.C

\*---------------------------------------------------------------------------*/

#ifndef fv_chuteSlopeForce_H
#define fv_chuteSlopeForce_H

#include "fvOption.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                       Class chuteSlopeForce Declaration
\*---------------------------------------------------------------------------*/

class chuteSlopeForce
:
    public option
{
    // Private Data

        //- Unit downslope direction
        vector flowDirection_;

        //- Inclination [deg]
        scalar thetaDeg_;

        //- Downslope acceleration |g| tan(theta) flowDirection [m/s^2]
        vector acceleration_;

        //- Ambient density whose weight the source leaves out [kg/m^3]
        scalar referenceDensity_;

        //- Whether addSup has reported its first application
        bool reportedApplication_;


    // Private Member Functions

        //- Read and check the entries, compute the acceleration
        void readCoeffs(const dictionary& dict);

        //- Log the first application (proof that the source acts)
        void reportApplication(const fvMatrix<vector>& eqn);

        //- No copy construct
        chuteSlopeForce(const chuteSlopeForce&) = delete;

        //- No copy assignment
        void operator=(const chuteSlopeForce&) = delete;


public:

    //- Runtime type information
    TypeName("chuteSlopeForce");


    // Constructors

        //- Construct from explicit source name and mesh
        chuteSlopeForce
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~chuteSlopeForce() = default;


    // Member Functions

        //- The downslope acceleration [m/s^2]
        //- Inclination of the chute [deg]
        scalar thetaDeg() const
        {
            return thetaDeg_;
        }

        const vector& acceleration() const
        {
            return acceleration_;
        }

        //- Add the acceleration to a kinematic momentum equation
        virtual void addSup
        (
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Add (rho - referenceDensity) times the acceleration to a
        //- momentum equation in rho U (interFoam)
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read source dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
