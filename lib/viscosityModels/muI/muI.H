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
    Foam::viscosityModels::muI

Group
    grpIncompressibleViscosityModels

Description
    The mu(I) rheology of dense granular flow as an incompressible
    viscosityModel: one phase of interFoam's incompressibleTwoPhaseMixture
    is a granular bed (paper Eqs. 36-41; Jop, Forterre & Pouliquen 2006,
    Nature 441, 727-730).

    Effective kinematic viscosity of the phase:
    \f[
        \nu = \frac{\mu(I)\, p_g}{\rho_b\, \dot\gamma},
        \qquad
        \mu(I) = \mu_s + \frac{\mu_2 - \mu_s}{I_0/I + 1},
        \qquad
        I = \frac{d\, \dot\gamma}{\sqrt{p_g/\rho_p}}
    \f]
    with
    \vartable
        \dot\gamma | shear rate sqrt(2) |symm(grad U)| [1/s]
        p_g        | granular (overburden) pressure p - pRef [Pa]
        \rho_b     | bulk density of the phase, its 'rho' entry [kg/m^3]
        \rho_p     | grain density [kg/m^3]
        d          | mean grain diameter [m]
    \endvartable

    The Barker & Gray (2017, J. Fluid Mech. 828, 5-32) partially regularised
    law replaces mu(I) below the lower well-posedness limit of the Jop law
    (law barkerGray2017Partial; see core/include/seg/muI.hpp).

    Regularisation (seg::effectiveViscosity): where the bed is at rest
    (gammaDot -> 0) and at the free surface (p_g -> 0) the viscosity is
    evaluated with
    \f[
        \dot\gamma_r = \sqrt{\dot\gamma^2 + \dot\gamma_{min}^2},
        \qquad
        p_r = \max(p_g, p_{min}),
        \qquad
        \nu = \min\left(\frac{\mu(I_r)\, p_r}{\rho_b\, \dot\gamma_r},
        \nu_{max}\right)
    \f]
    so nu is finite everywhere; above the free surface the phase fraction
    multiplies it away in the mixture viscosity.

    Pressure: interFoam registers 'p' after the two-phase mixture, whose
    constructor already calls correct(). The model therefore looks 'p' up
    each time it is corrected; as long as it does not exist (only that first
    call in interFoam) p_g = pMin is used, i.e. nu is the free-surface value,
    and interFoam recomputes the mixture before its first momentum equation.

    Diameter: if a volScalarField named by 'meanDiameterField' is registered
    (the local mean diameter M1/M0 [m] published by the DQMOM function
    object, paper Eq. 42) it is used; otherwise the constant 'd'. Where the
    field is not positive (no grains there, M0 = 0: air) d is used; a
    non-finite value is a FatalError. A 'meanDiameterField' given but not
    registered at the first time step (a misspelt name, or no function
    object) is a FatalError naming the entry and the dMean* fields that
    are registered; so is, without the entry, a case with dMean.<group>
    fields but no dMean. 'meanDiameterField none;' uses the constant d
    throughout (documented opt-out; no field looked up).

    Granular pressure: a bed's p - pRef is its overburden, positive below
    the free surface. At each write time the model counts the cells of its
    phase (alpha.<phase> > 0.5, when that field is registered) with p - pRef
    < 0, where p_r = pMin leaves them without friction. Above 5 % it prints
    a Warning naming the share, the lowest value and the known causes: a
    pressure-velocity coupling that has not converged (interFoam's momentum
    predictor with a bed held at nuMax, cases/rotatingDrum/README.md), a
    transient (an impulsive start), or a pRef that is not the ambient
    pressure; and that the cells may be no bed at all (grains in free fall,
    a jet from an inlet: about the ambient pressure, where no friction is
    right; cases/siloFilling's stream warns so). It does not stop the run
    (a spin-up or a jet passes through it); granseg's drum reports, where
    no grains fall freely, refuse such runs.

    Boundary values: the patch values of nu enter the wall shear stress, so
    they are computed from each patch's own shear rate (the wall-normal
    gradient), pressure and diameter, never left at a cap.

Usage
    In constant/transportProperties, for the granular phase:
    \verbatim
    solid
    {
        transportModel  muI;
        rho             1260;       // bulk density [kg/m^3]
        muICoeffs
        {
            law         jop2006;
            muS         0.176;
            mu2         0.643;
            I0          0.279;
            rhoP        2000;       // [kg/m^3]
            d           1.25e-3;    // [m]
            pRef        100;        // [Pa]
        }
    }
    \endverbatim

    Where the entries in muICoeffs are:
    \table
        Property   | Description                            | Required | Default
        law        | jop2006 or barkerGray2017Partial       | yes |
        muS        | static friction coefficient mu_s [-]   | yes |
        mu2        | limiting friction coefficient mu_2 [-] | yes |
        I0         | inertial number scale I_0 [-]          | yes |
        rhoP       | grain density [kg/m^3]                 | yes |
        d          | constant mean diameter [m]             | yes |
        pRef       | ambient pressure subtracted from p [Pa] | yes |
        meanDiameterField | mean diameter field [m]; none: the constant d | no | dMean if registered
        gammaDotMin | shear rate regularisation [1/s]       | no | 1e-3
        pMin       | pressure regularisation [Pa]           | no | 1e-2
        nuMax      | upper limit of nu [m^2/s]              | no | 1
    \endtable

    Dimensioned entries may carry units, e.g. 'rhoP [kg/m^3] 2000;'. The
    checks are 0 < mu_s < mu_2, I_0 > 0, rhoP, d, rho > 0, the core's
    ranges of muS, mu2, I0, rhoP, d, pRef, gammaDotMin and pMin
    (core/src/ranges.cpp; pRef within +-1e9 Pa, the two floors at most 1
    1/s and 1 Pa), the solid fraction's range for rho / rhoP, and positive
    numerical knobs; a violation is a FatalIOError naming the entry.

    The library is loaded from system/controlDict:
    \verbatim
    libs ("$FOAM_USER_LIBBIN/libgranularSegregation.so");
    \endverbatim

Note
    A bed at rest carries nu = nuMax (shear rate below gammaDotMin), a
    viscous diffusion number nu dt/dx^2 of thousands for the default
    nuMax = 1 m^2/s. At such diffusion numbers interFoam's PIMPLE with
    'momentumPredictor yes' and a few pressure correctors is unstable: the
    bed's speed grows from round-off (by about 3 per time step) to cm/s,
    and a Newtonian fluid of viscosity nuMax does the same, so the cause is
    the coupling, not this model. 'momentumPredictor no' in the PIMPLE
    dictionary holds a bed at rest (cases/rotatingDrum/README.md, "The
    drum at rest": the tilted drum then creeps below its bound), at the
    price of slower viscous transients (a drum's spin-up from rest); more
    'nCorrectors' help only while nu dt/dx^2 is moderate.

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muI_H
#define viscosityModels_muI_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

#include "seg/muI.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public viscosityModel
{
    // Private Data

        //- The friction law with its coefficients
        std::unique_ptr<seg::MuILaw> law_;

        //- Bulk density of the phase (its 'rho') [kg/m^3]
        scalar rhoBulk_;

        //- Grain density [kg/m^3]
        scalar rhoP_;

        //- Constant mean diameter [m]
        scalar d_;

        //- Ambient pressure subtracted from p [Pa]
        scalar pRef_;

        //- Name of the optional mean diameter field ('none': constant d)
        word meanDiameterFieldName_;

        //- Whether 'meanDiameterField' was given (then its field must be
        //  registered from the first time step on)
        bool meanDiameterFieldGiven_;

        //- Name of the coefficients' dictionary, for the messages
        fileName coeffsName_;

        //- Whether the diameter source was checked (at the first time step)
        bool diameterChecked_;

        //- Regularisation in dynamic-viscosity form (etaMax = rho nuMax)
        seg::ViscosityRegularisation regularisation_;

        //- Upper limit of nu [m^2/s]
        scalar nuMax_;

        //- Diameter source used at the last correct(), for the log
        enum class diameterSource { none, constant, field };
        diameterSource diameterSource_;

        //- Whether p was found at the last correct(), for the log
        bool pressureFound_;

        //- The phase fraction field of this phase: alpha.<phase>
        word alphaName_;

        //- The time index of the last granular-pressure check (the model
        //  is corrected several times per step: checked once)
        label pressureCheckedIndex_;

        //- The kinematic viscosity
        volScalarField nu_;


    // Private Member Functions

        //- Read and check the coefficients, print them
        void readCoeffs(const dictionary& viscosityProperties);

        //- The mean diameter field's value, or d where it is not positive;
        //  seg::InputError where it is not finite
        inline scalar localDiameter(scalar fieldValue) const;

        //- Kinematic viscosity for one cell or face
        inline scalar nuOf(scalar d, scalar gammaDot, scalar pg) const;

        //- Recompute nu_ in the cells and on every patch
        void calcNu();

        //- At the first correction of the time loop, without the mean
        //  diameter field: FatalError when 'meanDiameterField' was given
        //  (misspelt?) or, by default, when other dMean* fields exist
        //  (dMean.<fieldGroup> of a second instance) instead of dMean
        void checkDiameterSource(const objectRegistry& db);

        //- At write times: a Warning when more than 5 % of the phase's
        //  cells (alpha > 0.5) have p - pRef < 0 (see the description)
        void checkGranularPressure(const volScalarField& p) const;

        //- No copy construct
        muI(const muI&) = delete;

        //- No copy assignment
        void operator=(const muI&) = delete;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        //- Construct from components
        muI
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- Return the laminar viscosity
        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        //- Return the laminar viscosity for patch
        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Correct the laminar viscosity
        virtual void correct()
        {
            calcNu();
        }

        //- Read transportProperties dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
