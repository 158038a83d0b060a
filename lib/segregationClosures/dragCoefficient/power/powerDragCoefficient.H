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
    Foam::dragCoefficients::power

Group
    grpSegregationClosures

Description
    Drag coefficient growing (or falling) with the granular pressure and
    the inertial number (seg::PowerDragCoefficient):
    \f[
        c = c_0 \left(\frac{p}{p_0}\right)^{\beta_p}
                \left(\frac{I}{I_r}\right)^{\beta_I},
        \qquad I = \frac{\dot\gamma\, \bar d}{\sqrt{p/\rho_p}}
    \f]
    with the granular pressure \f$p = p_{field} - p_{Ref}\f$ (as the muI
    viscosity model takes it), the shear rate \f$\dot\gamma\f$ and the
    local mean diameter \f$\bar d = M_1/M_0\f$. p and I are evaluated in
    the cells, interpolated linearly to the faces and c taken there;
    p and I are bounded below by pMin and IMin (a free surface, a bed at
    rest). betaP = betaI = 0 gives constant c0 exactly.

    betaP > 0 slows the segregation under overburden (the trend Fry et al.
    2018 measured); the paper suggests depth-dependent coefficients.

Usage
    \verbatim
    dragCoefficient
    {
        type        power;
        c0          6e4;
        p0          100;
        betaP       0.5;
        Ir          0.1;
        betaI       0;
        rhoP        2500;
    }
    \endverbatim

    \table
        Property | Description                             | Type   | Req'd | Dflt
        c0       | reference drag [s^-2], > 0              | scalar | yes |
        p0       | reference pressure [Pa], > 0            | scalar | yes |
        betaP    | pressure exponent                       | scalar | no  | 0
        Ir       | reference inertial number, > 0          | scalar | yes |
        betaI    | inertial-number exponent                | scalar | no  | 0
        rhoP     | grain density [kg/m^3] (in I)           | scalar | if betaI != 0 |
        p        | pressure field                          | word   | no  | p
        pRef     | ambient pressure: p - pRef is granular [Pa] | scalar | no | the muI pRef
        pMin     | lower bound of p [Pa]                   | scalar | no  | 1
        IMin     | lower bound of I                        | scalar | no  | 1e-4
    \endtable

Note
    Without a `pRef` entry the ambient pressure is the `pRef` of the muI
    viscosity in constant/transportProperties (the one mu(I) uses, which
    dqmomSegregation checks against the air's pressure); with no muI phase
    there, `pRef` is required. Printed at start-up.

See also
    Foam::dragCoefficient
    Foam::viscosityModels::muI

References
    \verbatim
    Fry, A.M., Umbanhowar, P.B., Ottino, J.M., Lueptow, R.M. (2018).
        Effect of pressure on segregation in granular shear flows.
        Physical Review E 97, 062906.

    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eqs. 7-8 and 39.
    \endverbatim

SourceFiles
    powerDragCoefficient.C

\*---------------------------------------------------------------------------*/

#ifndef dragCoefficients_power_H
#define dragCoefficients_power_H

#include "dragCoefficient.H"

#include "seg/dragCoefficient.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragCoefficients
{

/*---------------------------------------------------------------------------*\
                            Class power Declaration
\*---------------------------------------------------------------------------*/

class power
:
    public dragCoefficient
{
    // Private Data

        //- The closure of the core
        std::unique_ptr<seg::PowerDragCoefficient> model_;

        //- Grain density [kg/m^3] (0: not needed, betaI = 0)
        scalar rhoP_;

        //- Pressure field and the ambient pressure [Pa]
        word pName_;
        scalar pRef_;


    // Private Member Functions

        //- pRef of dict, else the muI viscosity's pRef
        static scalar ambientPressure
        (
            const trackedDictionary& dict,
            const fvMesh& mesh
        );


public:

    //- Runtime type information
    TypeName("power");


    // Constructors

        power(const trackedDictionary& dict, const fvMesh& mesh);


    //- Destructor
    virtual ~power() = default;


    // Member Functions

        //- c at the faces' interpolated p and I
        virtual tmp<surfaceScalarField> faceValues
        (
            const volScalarField& gammaDot,
            const volScalarField& dMean
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragCoefficients
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
