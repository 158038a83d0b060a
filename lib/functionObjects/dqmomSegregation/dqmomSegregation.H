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
    Foam::functionObjects::dqmomSegregation

Group
    grpSolversFunctionObjects

Description
    Size segregation of a polydisperse granular phase in a VOF solution
    (interFoam): the population balance of the void-free volume density
    function solved by the direct quadrature method of moments (DQMOM) with
    the Marks et al. (2012) segregation-remixing closure, as in

        "CFD-PBE coupled model for size-driven segregation in polydisperse
        granular flows" (the project's specification), Eqs. 6-20,
        with Marks, Rognon & Einav (2012), J. Fluid Mech. 690, 499-511.

    With n quadrature nodes, weights \f$\phi_a\f$ and weighted nodes
    \f$\sigma_a = \phi_a \xi_a\f$ obey (Eqs. 15-16)
    \f[
        \ddt{\phi_a} + \div(\phi_a (\vec u + \vec v_{s,a}))
      - \div(D \grad \phi_a) = c^\phi_a, \qquad
        \ddt{\sigma_a} + \div(\sigma_a (\vec u + \vec v_{s,a}))
      - \div(D \grad \sigma_a) = c^\sigma_a
    \f]
    with the segregation velocity (Eqs. 7-10)
    \f[
        \vec v_{s,a} = \frac{\dot\gamma}{c}\left(\frac{\xi_a}{M_1} - 1\right)
        |\vec g| (\sin\theta\, \vec e_f + \cos\theta\, \vec e_n),
        \qquad \dot\gamma = \sqrt{2}\,|\symm(\grad \vec u)|
    \f]
    (large grains move up and downstream) and the sources of Eq. 18 with
    \f$\chi_a = D \phi_a |\grad \xi_a|^2\f$ (Eq. 20).

    Discretisation (first order in time, implicit in the bulk transport and
    the diffusion, explicit in the segregation flux):
    - The transported quantities are the phase-weighted \f$\alpha\phi_a\f$
      and \f$\alpha\sigma_a\f$, carried by the solver's own phase flux
      (alphaPhi0.<phase> of interFoam), so that \f$\sum_a \alpha \phi_a =
      \alpha\f$ holds discretely; the continuity error of the phase fraction
      (non-zero with semi-implicit MULES only) is removed by a
      \f$-\phi_a(\ddt{\alpha} + \div(\alpha\vec u))\f$ term.
    - The segregation flux is written as antisymmetric pair exchanges,
      \f$\phi_a (\xi_a - M_1)/M_1 = \sum_b \phi_a \phi_b (\xi_a - \xi_b)/M_1\f$
      (exact for \f$M_0 = 1\f$), each pair taken from the cell each node
      leaves (two-point upwind): the face fluxes sum to zero over the nodes
      exactly, weights stay in [0, 1] below the segregation Courant limit
      (the step is sub-cycled above maxSegregationCo) and each flux carries
      the node of the cell it leaves, so nodes stay within the PSD range.
    - Segregation and diffusion face fluxes are weighted by the face phase
      fraction \f$\min(\alpha_P, \alpha_N)\f$, which vanishes where one side
      is air: no class volume leaves the granular phase through the free
      surface. Segregation flux through non-coupled patches is zero.

    Method classes: each sieve class is a transported fraction with its
    fixed diameter (the same fluxes, no sigma equations, no sources), the
    accuracy reference of DQMOM.

    Publishes the mean diameter dMean = M1/M0 [m] (looked up by the mu(I)
    viscosity model) and, at write times, the fields weight<a>, sigma<a>,
    node<a> [m], M0..M3 [m^k]. Fields present at the start time are read
    (restart). Every output interval it writes the layer statistics of a
    streamwise window to postProcessing/<name>/<startTime>/layers.dat
    (columns t_s,layer,M0,M1_mm,M2_mm2,M3_mm3,xi1_mm,w1,xi2_mm,w2) and the
    local bed depth to depth.dat. Every value is finite: a layer whose
    moments admit no two distinct nodes (a single size: a fully segregated
    layer, a monodisperse bed) reports the single node M1/M0 with weight M0
    and repeats it with weight 0, as reduced1d's layers.csv; a layer without
    granular volume reports zeros (layerStatistics.H).

Usage
    \verbatim
    segregation
    {
        type            dqmomSegregation;
        libs            ("$FOAM_USER_LIBBIN/libgranularSegregation.so");
        alpha           alpha.solid;
        method          dqmom;
        nodes           2;
        psdFile         "<constant>/psd.csv";
        c               6e4;
        D               1.2e-5;
        layers
        {
            centre      0.8;
            halfWidth   0.1;
            thickness   4e-3;
        }
        writeControl    adjustableRunTime;
        writeInterval   0.1;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                            | Required | Default
        type         | dqmomSegregation                       | yes |
        alpha        | granular phase-fraction field          | yes |
        U            | velocity field                         | no  | U
        alphaPhi     | phase flux of alpha                    | no  | alphaPhi0.<phase>
        method       | dqmom or classes                       | yes |
        nodes        | quadrature nodes n (1..5, dqmom)       | no  | 2
        psdFile      | CSV diameter_mm,volume_fraction        | psdFile or psd |
        psd          | ((diameter_m fraction) ...)            | psdFile or psd |
        c            | inter-particle drag coefficient [s^-2] | yes |
        diffusivityModel | constant or shearScaled            | no  | constant
        D            | constant diffusivity [m^2/s]           | if constant |
        a            | D = a gammaDot dMean^2 [-]             | if shearScaled |
        normal       | base normal, pointing up               | without chuteSlopeForce |
        gravity      | gravity override [m/s^2]               | no  | g + chuteSlopeForce
        flowDirection| downslope direction                    | if theta = 0 |
        layers       | layer statistics (centre, halfWidth, thickness, base) | no |
        maxSegregationCo | sub-cycling limit of the explicit segregation | no | 0.5
        alphaMin     | phase fraction of the granular faces in grad(xi) | no | 1e-3
        alphaRegularisation | inertia added where alpha -> 0  | no  | 1e-10
        collapseTolerance | node collapse in the source solve  | no  | 1e-6
        transportInterval | flow time steps per population-balance step | no | 1
        shareOperator | one transport matrix for all fields when possible | no | true
    \endtable

    transportInterval N > 1 advances the population balance once every N
    time steps of the solver, by their sum, with the time-averaged phase
    flux: the phase continuity of the N steps holds exactly (the alpha
    change telescopes), the implicit bulk transport stays bounded, the
    explicit segregation is sub-cycled by its own Courant number, and the
    mean diameter seen by mu(I) lags by at most N - 1 steps. The step is
    also taken at write times and before layer output, so written fields and
    layers.dat are those of the current time and a restart reproduces the
    uninterrupted run. The segregation time scale is hundreds of flow time
    steps (segregation Co ~ 1e-3 to 1e-2 per step in the paper's chute):
    README.md gives the cost and the error of N = 1, 5, 10.

    The equations read their schemes and solvers like any field:
    divSchemes div(<alphaPhi>,dqmom) (bulk transport), div(segregation,dqmom)
    (Gauss upwind, vanLeer or Minmod: the face reconstruction of the
    explicit segregation flux), laplacianSchemes laplacian(Dalpha,dqmom),
    solvers "(weight|sigma).*". The bulk convection is implicit upwind
    plus, for any other scheme (linear, linearUpwind, vanLeer, ...), the
    explicit deferred correction alphaPhi (psi_f - psi_f,upwind) of the
    start-of-step field, on the faces between granular cells (upwind at the
    free surface): the matrix stays an M-matrix (positive diagonal in
    nearly empty cells, where implicit central weights fail). A limiter
    that depends on the field (TVD, NVD, limited gradients) makes the
    corrections of the weights sum to round-off only up to the limiting;
    the projection onto sum 1 below takes the rest. interFoam must not
    sub-cycle alpha (nAlphaSubCycles 1): its alphaPhi0 is then the flux of
    the whole step.

    All weights and weighted nodes obey the same implicit operator; on an
    orthogonal mesh (or without diffusion) it is assembled once per step and
    shared, each field adding its own patch coefficients (fixedValue inlet
    values) and sources; otherwise, or with shareOperator false, each field
    assembles its own. When every field's
    solver is smoothSolver with the GaussSeidel smoother, the fields on the
    shared operator are solved together by fusedGaussSeidel (the same
    algorithm and controls per field, one pass over the matrix per sweep
    for all of them); any other solver solves field by field.

    Boundary conditions of fields created at start-up follow alpha's
    patches: fixedValue (and derived) alpha patches get the PSD's inflow
    weights and weighted nodes, constraint patches (cyclic, processor,
    empty, symmetry) their own type, all others (walls, inletOutlet outlets
    and atmosphere) zero gradient. Fields present at the start time are
    read with their own boundary conditions.

Note
    The gravity and the chute axes come from constant/g plus the acceleration
    of a chuteSlopeForce fvOption (constant/g then normal to the base), or
    from the entries normal and gravity.

SourceFiles
    dqmomSegregation.C
    dqmomSegregationSetup.C
    dqmomSegregationTransport.C
    fusedGaussSeidel.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_dqmomSegregation_H
#define functionObjects_dqmomSegregation_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatricesFwd.H"
#include "convectionScheme.H"
#include "Enum.H"
#include "layerStatistics.H"

#include "seg/dqmomSources.hpp"
#include "seg/segregation.hpp"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class dqmomSegregation Declaration
\*---------------------------------------------------------------------------*/

class dqmomSegregation
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- Population balance method
    enum class methodType { dqmom, classes };

    static const Enum<methodType> methodTypeNames;

    //- Face reconstruction of the segregation flux
    enum class segregationSchemeType { upwind, vanLeer, Minmod };

    static const Enum<segregationSchemeType> segregationSchemeTypeNames;


private:

    // Private Data

        //- Names of the phase fraction, velocity and phase flux
        word alphaName_;
        word UName_;
        word alphaPhiName_;

        methodType method_;

        //- Number of transported weights (nodes, or classes)
        label n_;

        //- Drag coefficient c [s^-2]
        scalar c_;

        //- Diffusivity closure
        std::unique_ptr<seg::Diffusivity> diffusivity_;

        //- Gravity (total, incl. chute slope force) [m/s^2]
        vector gravity_;

        //- Base normal (up) and downslope direction
        vector normal_;
        vector flowDirection_;

        //- |g| (sin(theta) e_f + cos(theta) e_n): gravity reflected in the base
        vector segregationAcceleration_;

        //- The PSD [m] and its moment range
        scalarList psdDiameters_;
        scalarList psdFractions_;
        scalar dMin_;
        scalar dMax_;

        //- Inflow (and initial) weights and nodes [m]
        scalarList inflowWeights_;
        scalarList inflowNodes_;

        // Numerical controls (printed at start-up)
        segregationSchemeType segregationScheme_;
        scalar segregationCo_;
        scalar maxSegregationCo_;
        scalar alphaMin_;
        scalar alphaRegularisation_;
        scalar collapseTolerance_;

        //- Flow time steps per population-balance step
        label transportInterval_;

        //- Bulk convection scheme other than upwind: deferred correction
        bool deferredCorrection_;

        //- Share one assembled operator between the fields when possible
        bool shareOperator_;

        // The pending interval (transportInterval > 1)

            //- Flow steps accumulated, and their total time [s]
            label intervalSteps_;
            scalar intervalTime_;

            //- Sum of alphaPhi deltaT over the interval [m^3]
            std::unique_ptr<surfaceScalarField> alphaPhiSum_;

            //- Phase fraction at the start of the interval
            std::unique_ptr<volScalarField> alphaStart_;

        //- Time step [s] and start time [s] of the population-balance step
        //  being taken
        scalar stepDeltaT_;
        scalar stepStartTime_;

        //- Transported weights phi_a, weighted nodes sigma_a (dqmom) and
        //  nodes xi_a [m]
        PtrList<volScalarField> weights_;
        PtrList<volScalarField> sigmas_;
        PtrList<volScalarField> nodes_;

        //- Moments M0..M3 [m^k] and the mean diameter M1/M0 [m]
        PtrList<volScalarField> moments_;
        std::unique_ptr<volScalarField> dMean_;

        //- Source solver (n > 2)
        std::unique_ptr<seg::DqmomSourceSolver> sourceSolver_;

        //- Layer statistics (optional)
        std::unique_ptr<layerStatistics> layers_;

        //- Output file of the bed depth
        autoPtr<OFstream> depthFilePtr_;

        // Work fields, kept between steps to avoid reallocation

            //- Shear rate sqrt(2)|symm(grad U)| [1/s]
            std::unique_ptr<volScalarField> gammaDot_;

            //- a_s & S_f [m^3/s^2] (geometry)
            std::unique_ptr<surfaceScalarField> segregationAreaFlux_;


    // Private Member Functions

        //- Read the PSD (psdFile or psd) in metres
        void readPsd(const dictionary& dict);

        //- Inflow weights and nodes from the PSD (Wheeler inversion)
        void setInflowQuadrature(const dictionary& dict);

        //- Gravity and chute axes
        void readGravity(const dictionary& dict);

        //- Diffusivity closure
        void readDiffusivity(const dictionary& dict);

        //- Create (or read) the transported and derived fields
        void createFields();

        //- Patch types of the transported fields, from those of alpha
        wordList transportedPatchTypes() const;

        //- A transported field: read at the start time if present, else
        //  uniform with fixed-value patches at the inflow value
        volScalarField* newTransportedField
        (
            const word& name,
            const dimensionSet& dims,
            const scalar inflowValue
        ) const;

        //- Nodes, moments and dMean from the transported fields
        void updateDerivedFields();

        //- Update and return the shear rate sqrt(2)|symm(grad U)| [1/s]
        const volScalarField& updateShearRate();

        //- a_s & S_f [m^3/s^2], computed once (again if the mesh moves)
        const surfaceScalarField& segregationAreaFlux();

        //- Face phase fraction min(alpha_P, alpha_N), >= 0
        tmp<surfaceScalarField> facePhaseFraction
        (
            const volScalarField& alpha
        ) const;

        //- Diffusivity field [m^2/s]
        tmp<volScalarField> diffusivityField
        (
            const volScalarField& gammaDot
        ) const;

        //- Explicit segregation update of the weights (and sigmas) at the
        //  old phase fraction, sub-cycled below maxSegregationCo; returns
        //  the number of sub-cycles. nodeGradients: the granular gradients
        //  of the start-of-step nodes if already computed (else empty),
        //  overwritten by the sub-cycles. Leaves the nodes and moments of
        //  the last sub-cycle's start: the caller updates them.
        label segregate
        (
            const volScalarField::Internal& alpha0,
            const surfaceScalarField& alphaFace0,
            const surfaceScalarField& kappa,
            PtrList<volVectorField>& nodeGradients
        );

        //- Net segregation inflow [m^3/s] of alpha phi_a (and alpha
        //  sigma_a) into each cell for the current state, with the face
        //  coefficient kappa = alpha_f (gammaDot_f / c) (a_s & S_f)
        //  [m^3/s]; maxRelativeOutflow[celli] is the largest outflow of a
        //  node relative to its weight [m^3/s]; gradW, gradX: granular
        //  gradients of the weights and nodes (limited reconstruction
        //  only); outflow: work space
        void segregationRates
        (
            const surfaceScalarField& kappa,
            const PtrList<volVectorField>& gradW,
            const PtrList<volVectorField>& gradX,
            List<scalarField>& weightRates,
            List<scalarField>& sigmaRates,
            List<scalarField>& outflow,
            scalarField& maxRelativeOutflow
        ) const;

        //- DQMOM sources alpha0 c^phi_a, alpha0 c^sigma_a [per s, m/s]
        //  from the granular node gradients; D: the diffusivity field, or
        //  nullptr for the constant one
        void dqmomSources
        (
            const volScalarField& alpha,
            const volScalarField* D,
            const PtrList<volVectorField>& nodeGradients,
            List<scalarField>& cPhi,
            List<scalarField>& cSigma
        ) const;

        //- Gauss gradient of a node restricted to the granular faces
        tmp<volVectorField> granularGradient
        (
            const volScalarField& xi,
            const surfaceScalarField& alphaFace
        ) const;

        //- Granular gradients of a list of fields, coupled patches updated
        void granularGradients
        (
            const PtrList<volScalarField>& fields,
            const surfaceScalarField& alphaFace,
            PtrList<volVectorField>& gradients
        ) const;

        //- Implicit operator of the bulk transport and diffusion of psi:
        //  ddt (phase-weighted, without its explicit part), div(alphaPhi
        //  psi), continuity error and diffusion
        tmp<fvScalarMatrix> transportOperator
        (
            const volScalarField& psi,
            const scalarField& alpha1,
            const volScalarField::Internal& continuityError,
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField* DalphaFace
        ) const;

        //- Coefficients of the transport operator of psi on the
        //  non-coupled patch patchi (the Gauss schemes' boundary terms)
        void transportPatchCoeffs
        (
            const volScalarField& psi,
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField* DalphaFace,
            const label patchi,
            scalarField& internalCoeffs,
            scalarField& boundaryCoeffs
        ) const;

        //- Whether the operator assembled for psi can be shared by the
        //  other fields: no field-dependent explicit part, and its
        //  non-coupled patch coefficients reproduced by
        //  transportPatchCoeffs
        bool shareableOperator
        (
            fvScalarMatrix& op,
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField* DalphaFace
        ) const;

        //- The shared operator applied to psi: its coupled-patch
        //  coefficients, psi's own non-coupled patch coefficients and,
        //  withCoefficients, a copy of its cell and face coefficients
        tmp<fvScalarMatrix> sharedOperator
        (
            const volScalarField& psi,
            const fvScalarMatrix& shared,
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField* DalphaFace,
            const bool withCoefficients
        ) const;

        //- alphaPhi on the faces between granular cells (alphaFace >=
        //  alphaMin), zero elsewhere: the faces of the deferred correction
        tmp<surfaceScalarField> granularFlux
        (
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField& alphaFace
        ) const;

        //- Right-hand side of the transport of psi without its patch
        //  terms: the explicit time part timeCoeff psi* (timeCoeff =
        //  (alpha0 + regularisation) V/dt), source V, and minus the
        //  deferred correction of the implicit upwind convection to
        //  correctionScheme (when not null): the granularFlux-weighted sum
        //  over each cell's faces of psi_f - psi_f,upwind
        tmp<scalarField> explicitSource
        (
            const volScalarField& psi,
            const scalarField& source,
            const scalarField& timeCoeff,
            const fv::convectionScheme<scalar>* correctionScheme,
            const surfaceScalarField& alphaPhi,
            const surfaceScalarField* granularFlux
        ) const;

        //- One population-balance step of length deltaT from the phase
        //  fraction alphaOld to the current one, with the phase flux
        //  alphaPhi (the mean over the step)
        void advance
        (
            const volScalarField& alphaOld,
            const surfaceScalarField& alphaPhi,
            const scalar deltaT
        );

        //- Take the step of the pending interval, if any
        void advancePending();

        //- Stop with FatalError if a field is not finite, after writing the
        //  last good state
        void checkFinite
        (
            const List<scalarField>& weights0,
            const List<scalarField>& sigmas0
        );

        //- Write the transported and derived fields
        void writeFields() const;

        //- No copy construct
        dqmomSegregation(const dqmomSegregation&) = delete;

        //- No copy assignment
        void operator=(const dqmomSegregation&) = delete;


public:

    //- Runtime type information
    TypeName("dqmomSegregation");


    // Constructors

        //- Construct from Time and dictionary
        dqmomSegregation
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~dqmomSegregation();


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Advance the population balance by the solver's last time step
        //  (or accumulate it, transportInterval > 1)
        virtual bool execute();

        //- Write the layer statistics
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
