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

Description
    One time step of dqmomSegregation: explicit segregation (sub-cycled),
    then implicit bulk transport and diffusion with the DQMOM sources.

\*---------------------------------------------------------------------------*/

#include "dqmomSegregation.H"
#include "fvc.H"
#include "fvm.H"
#include "fvScalarMatrix.H"
#include "coupledFvPatch.H"
#include "profiling.H"
#include "fusedGaussSeidel.H"
#include "convectionScheme.H"
#include "gaussConvectionScheme.H"
#include "upwind.H"

#include <cmath>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::volScalarField&
Foam::functionObjects::dqmomSegregation::updateShearRate()
{
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);

    if (!gammaDot_)
    {
        gammaDot_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "dqmomGammaDot",
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh_,
                dimensionedScalar(dimless/dimTime, Zero),
                calculatedFvPatchScalarField::typeName
            )
        );
    }
    volScalarField& gammaDot = *gammaDot_;

    // sqrt(2 S:S) = sqrt(2) ||S|| (Eq. 9), cell by cell from the velocity
    // gradient: no temporary symmetric-tensor fields
    const tmp<volTensorField> tgradU(fvc::grad(U));
    const volTensorField& gradU = tgradU();

    const scalar sqrt2 = sqrt(2.0);

    scalarField& gc = gammaDot.primitiveFieldRef();
    const tensorField& Gc = gradU.primitiveField();
    forAll(gc, celli)
    {
        gc[celli] = sqrt2*mag(symm(Gc[celli]));
    }

    volScalarField::Boundary& gb = gammaDot.boundaryFieldRef();
    forAll(gb, patchi)
    {
        scalarField& gp = gb[patchi];
        const tensorField& Gp = gradU.boundaryField()[patchi];
        forAll(gp, facei)
        {
            gp[facei] = sqrt2*mag(symm(Gp[facei]));
        }
    }

    return gammaDot;
}


const Foam::surfaceScalarField&
Foam::functionObjects::dqmomSegregation::segregationAreaFlux()
{
    // a_s & S_f [m^3/s^2]: geometry, recomputed only if the mesh moves
    if (!segregationAreaFlux_ || mesh_.moving())
    {
        segregationAreaFlux_.reset
        (
            new surfaceScalarField
            (
                "dqmomSegregationAreaFlux",
                dimensionedVector
                (
                    "as",
                    dimAcceleration,
                    segregationAcceleration_
                )
              & mesh_.Sf()
            )
        );
    }
    return *segregationAreaFlux_;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::functionObjects::dqmomSegregation::facePhaseFraction
(
    const volScalarField& alpha
) const
{
    tmp<surfaceScalarField> tface
    (
        new surfaceScalarField
        (
            IOobject
            (
                "dqmomAlphaFace",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    surfaceScalarField& face = tface.ref();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    forAll(own, facei)
    {
        face[facei] = max(min(alpha[own[facei]], alpha[nei[facei]]), 0);
    }

    forAll(mesh_.boundary(), patchi)
    {
        const fvPatchScalarField& ap = alpha.boundaryField()[patchi];
        fvsPatchScalarField& fp = face.boundaryFieldRef()[patchi];

        if (ap.coupled())
        {
            fp = max(min(ap.patchInternalField(), ap.patchNeighbourField()), scalar(0));
        }
        else
        {
            // The patch value: zero at the free surface (air), the inflow's
            // at an inlet
            fp = max(min(ap.patchInternalField(), ap), scalar(0));
        }
    }

    return tface;
}


Foam::tmp<Foam::volScalarField>
Foam::functionObjects::dqmomSegregation::diffusivityField
(
    const volScalarField& gammaDot
) const
{
    tmp<volScalarField> tD
    (
        new volScalarField
        (
            IOobject
            (
                "dqmomD",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar("D", dimArea/dimTime, diffusivity_->coefficient())
        )
    );

    if (diffusivity_->isShearScaled())
    {
        volScalarField& D = tD.ref();
        const volScalarField& d = *dMean_;
        forAll(D, celli)
        {
            D[celli] = (*diffusivity_)(gammaDot[celli], d[celli]);
        }
        forAll(D.boundaryField(), patchi)
        {
            scalarField Dp(D.boundaryField()[patchi].size());
            const scalarField& gp = gammaDot.boundaryField()[patchi];
            const scalarField& dp = d.boundaryField()[patchi];
            forAll(Dp, facei)
            {
                Dp[facei] = (*diffusivity_)(gp[facei], dp[facei]);
            }
            D.boundaryFieldRef()[patchi] == Dp;
        }
    }

    return tD;
}


void Foam::functionObjects::dqmomSegregation::segregationRates
(
    const surfaceScalarField& kappa,
    const PtrList<volVectorField>& gradW,
    const PtrList<volVectorField>& gradX,
    List<scalarField>& weightRates,
    List<scalarField>& sigmaRates,
    List<scalarField>& outflow,
    scalarField& maxRelativeOutflow
) const
{
    const bool withSigma = (method_ == methodType::dqmom);
    const bool limited = (segregationScheme_ != segregationSchemeType::upwind);
    const volScalarField& M1 = moments_[1];

    // Outflow of each node from each cell [m^3/s], for the Courant number
    for (label a = 0; a < n_; ++a)
    {
        weightRates[a] = 0;
        if (withSigma) sigmaRates[a] = 0;
        outflow[a] = 0;
    }

    // TVD limiter psi(r), psi <= 2r and <= 2
    const segregationSchemeType scheme = segregationScheme_;
    auto limiter = [scheme](scalar r)
    {
        if (scheme == segregationSchemeType::vanLeer)
        {
            return (r + mag(r))/(1 + mag(r));
        }
        return max(min(r, scalar(1)), scalar(0));   // Minmod
    };

    // Face value of a cell field reconstructed from the side 'from' (value
    // vFrom, gradient gFrom, d pointing from 'from' to the other side)
    auto reconstruct = [&](scalar vFrom, scalar vTo, const vector& gFrom,
                           const vector& d)
    {
        const scalar jump = vTo - vFrom;
        if (mag(jump) < VSMALL)
        {
            return vFrom;
        }
        const scalar r = 2*(gFrom & d)/jump - 1;
        return vFrom + 0.5*limiter(r)*jump;
    };

    // Face state: cell values of both sides and the values reconstructed
    // at the face from each side
    scalarField wP(n_), wN(n_), xP(n_), xN(n_);
    scalarField wPf(n_), wNf(n_), xPf(n_), xNf(n_);
    scalarField Fw(n_), Fs(n_), outP(n_), outN(n_);

    // Pair exchange G_ab = k_f (xi_a - xi_b)_f / M1_f phi_a phi_b with each
    // node taken from the side it leaves; Fw[a] is the flux of alpha phi_a
    // from P to N, Fs[a] that of alpha sigma_a.
    auto faceFluxes = [&](scalar k, scalar M1f, scalar lambda)
    {
        Fw = 0;
        Fs = 0;
        outP = 0;
        outN = 0;
        for (label a = 0; a < n_; ++a)
        {
            const scalar xa = lambda*xP[a] + (1 - lambda)*xN[a];
            for (label b = a + 1; b < n_; ++b)
            {
                const scalar xb = lambda*xP[b] + (1 - lambda)*xN[b];
                const scalar cab = k*(xa - xb)/M1f;
                if (cab > 0)
                {
                    // a leaves P, b leaves N
                    const scalar G = cab*wPf[a]*wNf[b];
                    Fw[a] += G;
                    Fw[b] -= G;
                    Fs[a] += G*xPf[a];
                    Fs[b] -= G*xNf[b];
                    outP[a] += G;
                    outN[b] += G;
                }
                else
                {
                    // a leaves N, b leaves P
                    const scalar G = -cab*wNf[a]*wPf[b];
                    Fw[a] -= G;
                    Fw[b] += G;
                    Fs[a] -= G*xNf[a];
                    Fs[b] += G*xPf[b];
                    outN[a] += G;
                    outP[b] += G;
                }
            }
        }
    };

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceScalarField& weights = mesh_.weights();
    const volVectorField& C = mesh_.C();

    // Neighbour gradients of the face being processed
    List<vector> gWN(n_, Zero), gXN(n_, Zero);

    auto setFaceValues = [&](const vector& d, label P)
    {
        for (label a = 0; a < n_; ++a)
        {
            if (limited)
            {
                wPf[a] = reconstruct(wP[a], wN[a], gradW[a][P], d);
                wNf[a] = reconstruct(wN[a], wP[a], gWN[a], -d);
                if (withSigma)
                {
                    xPf[a] = reconstruct(xP[a], xN[a], gradX[a][P], d);
                    xNf[a] = reconstruct(xN[a], xP[a], gXN[a], -d);
                }
                else
                {
                    xPf[a] = xP[a];
                    xNf[a] = xN[a];
                }
            }
            else
            {
                wPf[a] = wP[a];
                wNf[a] = wN[a];
                xPf[a] = xP[a];
                xNf[a] = xN[a];
            }
        }
    };


    forAll(own, facei)
    {
        const scalar k = kappa[facei];
        if (k == 0) continue;

        const label P = own[facei];
        const label N = nei[facei];
        for (label a = 0; a < n_; ++a)
        {
            wP[a] = weights_[a][P];
            wN[a] = weights_[a][N];
            xP[a] = nodes_[a][P];
            xN[a] = nodes_[a][N];
            if (limited)
            {
                gWN[a] = gradW[a][N];
                if (withSigma) gXN[a] = gradX[a][N];
            }
        }
        setFaceValues(C[N] - C[P], P);

        const scalar lambda = weights[facei];
        const scalar M1f = lambda*M1[P] + (1 - lambda)*M1[N];

        faceFluxes(k, M1f, lambda);

        for (label a = 0; a < n_; ++a)
        {
            weightRates[a][P] -= Fw[a];
            weightRates[a][N] += Fw[a];
            if (withSigma)
            {
                sigmaRates[a][P] -= Fs[a];
                sigmaRates[a][N] += Fs[a];
            }
            outflow[a][P] += outP[a];
            outflow[a][N] += outN[a];
        }
    }

    // Coupled patches (cyclic, processor): the same exchange seen from this
    // side, antisymmetric with the other side's. Segregation flux through
    // non-coupled patches is zero.
    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        if (!patch.coupled()) continue;

        const scalarField& kp = kappa.boundaryField()[patchi];
        const scalarField& lambdap = weights.boundaryField()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const vectorField delta(patch.delta());

        List<scalarField> wNb(n_), xNb(n_);
        List<vectorField> gWNb(limited ? n_ : 0), gXNb(limited ? n_ : 0);
        for (label a = 0; a < n_; ++a)
        {
            wNb[a] = weights_[a].boundaryField()[patchi].patchNeighbourField();
            xNb[a] = nodes_[a].boundaryField()[patchi].patchNeighbourField();
            if (limited)
            {
                gWNb[a] = gradW[a].boundaryField()[patchi].patchNeighbourField();
                if (withSigma)
                {
                    gXNb[a] =
                        gradX[a].boundaryField()[patchi].patchNeighbourField();
                }
                else
                {
                    gXNb[a] = vectorField(faceCells.size(), Zero);
                }
            }
        }
        const scalarField M1Nb(M1.boundaryField()[patchi].patchNeighbourField());

        forAll(faceCells, facei)
        {
            const scalar k = kp[facei];
            if (k == 0) continue;

            const label P = faceCells[facei];
            for (label a = 0; a < n_; ++a)
            {
                wP[a] = weights_[a][P];
                wN[a] = wNb[a][facei];
                xP[a] = nodes_[a][P];
                xN[a] = xNb[a][facei];
                if (limited)
                {
                    gWN[a] = gWNb[a][facei];
                    gXN[a] = gXNb[a][facei];
                }
            }
            setFaceValues(delta[facei], P);

            const scalar lambda = lambdap[facei];
            const scalar M1f = lambda*M1[P] + (1 - lambda)*M1Nb[facei];

            faceFluxes(k, M1f, lambda);

            for (label a = 0; a < n_; ++a)
            {
                weightRates[a][P] -= Fw[a];
                if (withSigma) sigmaRates[a][P] -= Fs[a];
                outflow[a][P] += outP[a];
            }
        }
    }

    // Largest outflow rate relative to the node's content alpha-free
    // [m^3/s per unit weight]
    maxRelativeOutflow = 0;
    for (label a = 0; a < n_; ++a)
    {
        forAll(maxRelativeOutflow, celli)
        {
            const scalar w = weights_[a][celli];
            if (w > VSMALL)
            {
                maxRelativeOutflow[celli] =
                    max(maxRelativeOutflow[celli], outflow[a][celli]/w);
            }
        }
    }
}


void Foam::functionObjects::dqmomSegregation::granularGradients
(
    const PtrList<volScalarField>& fields,
    const surfaceScalarField& alphaFace,
    PtrList<volVectorField>& gradients
) const
{
    gradients.setSize(fields.size());
    forAll(fields, a)
    {
        gradients.set(a, granularGradient(fields[a], alphaFace).ptr());
        gradients[a].correctBoundaryConditions();
    }
}


Foam::label Foam::functionObjects::dqmomSegregation::segregate
(
    const volScalarField::Internal& alpha0,
    const surfaceScalarField& alphaFace0,
    const surfaceScalarField& kappa,
    PtrList<volVectorField>& nodeGradients
)
{
    const bool withSigma = (method_ == methodType::dqmom);
    const bool limited = (segregationScheme_ != segregationSchemeType::upwind);
    const scalarField& V = mesh_.V();
    const scalar deltaT = stepDeltaT_;
    const label nCells = mesh_.nCells();

    List<scalarField> weightRates(n_, scalarField(nCells));
    List<scalarField> sigmaRates(withSigma ? n_ : 0, scalarField(nCells));
    List<scalarField> outflow(n_, scalarField(nCells));
    scalarField relativeOutflow(nCells);

    // Gradients of the limited reconstruction, granular faces only; those
    // of the nodes at the start of the step come with nodeGradients
    PtrList<volVectorField> gradW;
    PtrList<volVectorField> noGradients;

    label nSub = 1;
    scalar dt = deltaT;

    for (label sub = 0; sub < nSub; ++sub)
    {
        if (limited)
        {
            granularGradients(weights_, alphaFace0, gradW);
            if (withSigma && (sub > 0 || nodeGradients.size() != n_))
            {
                granularGradients(nodes_, alphaFace0, nodeGradients);
            }
        }

        segregationRates
        (
            kappa,
            gradW,
            (limited && withSigma) ? nodeGradients : noGradients,
            weightRates,
            sigmaRates,
            outflow,
            relativeOutflow
        );

        if (sub == 0)
        {
            // Segregation Courant number: the fraction of a node's content
            // of a cell that leaves it in one step, from the start-of-step
            // state
            scalar Co = 0;
            forAll(relativeOutflow, celli)
            {
                if (alpha0[celli] > VSMALL)
                {
                    Co = max
                    (
                        Co,
                        deltaT*relativeOutflow[celli]/(alpha0[celli]*V[celli])
                    );
                }
            }
            reduce(Co, maxOp<scalar>());
            segregationCo_ = Co;

            nSub = max(1, label(std::ceil(Co/maxSegregationCo_)));
            dt = deltaT/nSub;
        }

        forAll(V, celli)
        {
            if (!(alpha0[celli] > VSMALL)) continue;

            const scalar f = dt/(alpha0[celli]*V[celli]);
            for (label a = 0; a < n_; ++a)
            {
                weights_[a][celli] += f*weightRates[a][celli];
                if (withSigma) sigmas_[a][celli] += f*sigmaRates[a][celli];
            }
        }

        for (label a = 0; a < n_; ++a)
        {
            weights_[a].correctBoundaryConditions();
            if (withSigma) sigmas_[a].correctBoundaryConditions();
        }

        // The next sub-cycle needs the nodes and M1 of the new state; after
        // the last one the bulk transport needs neither (execute() updates
        // them at the end of the step)
        if (sub + 1 < nSub)
        {
            updateDerivedFields();
        }
    }

    return nSub;
}


Foam::tmp<Foam::volVectorField>
Foam::functionObjects::dqmomSegregation::granularGradient
(
    const volScalarField& xi,
    const surfaceScalarField& alphaFace
) const
{
    // Gauss gradient, zero-gradient across the faces that are not granular
    // (alpha_f < alphaMin) so that stale nodes of the air cells do not
    // enter the sources
    tmp<volVectorField> tgrad
    (
        new volVectorField
        (
            IOobject
            (
                "dqmomGradXi",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedVector(xi.dimensions()/dimLength, Zero)
        )
    );
    vectorField& g = tgrad.ref().primitiveFieldRef();

    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceVectorField& Sf = mesh_.Sf();
    const surfaceScalarField& weights = mesh_.weights();

    forAll(own, facei)
    {
        if (alphaFace[facei] < alphaMin_) continue;
        const label P = own[facei];
        const label N = nei[facei];
        const scalar lambda = weights[facei];
        const scalar xf = lambda*xi[P] + (1 - lambda)*xi[N];
        g[P] += Sf[facei]*(xf - xi[P]);
        g[N] -= Sf[facei]*(xf - xi[N]);
    }

    forAll(mesh_.boundary(), patchi)
    {
        const fvPatch& patch = mesh_.boundary()[patchi];
        const fvPatchScalarField& xp = xi.boundaryField()[patchi];
        const scalarField& ap = alphaFace.boundaryField()[patchi];
        const vectorField& Sp = Sf.boundaryField()[patchi];
        const labelUList& faceCells = patch.faceCells();

        if (patch.coupled())
        {
            const scalarField xN(xp.patchNeighbourField());
            const scalarField& lambda = weights.boundaryField()[patchi];
            forAll(faceCells, facei)
            {
                if (ap[facei] < alphaMin_) continue;
                const label P = faceCells[facei];
                const scalar xf =
                    lambda[facei]*xi[P] + (1 - lambda[facei])*xN[facei];
                g[P] += Sp[facei]*(xf - xi[P]);
            }
        }
        else
        {
            forAll(faceCells, facei)
            {
                if (ap[facei] < alphaMin_) continue;
                const label P = faceCells[facei];
                g[P] += Sp[facei]*(xp[facei] - xi[P]);
            }
        }
    }

    g /= mesh_.V();

    return tgrad;
}


void Foam::functionObjects::dqmomSegregation::dqmomSources
(
    const volScalarField& alpha,
    const volScalarField* D,
    const PtrList<volVectorField>& nodeGradients,
    List<scalarField>& cPhi,
    List<scalarField>& cSigma
) const
{
    // chi_a = D phi_a |grad xi_a|^2 (Eq. 20)
    List<scalarField> chi(n_);
    for (label a = 0; a < n_; ++a)
    {
        if (D)
        {
            chi[a] = D->primitiveField()*weights_[a].primitiveField();
        }
        else
        {
            chi[a] = diffusivity_->coefficient()*weights_[a].primitiveField();
        }
        chi[a] *= magSqr(nodeGradients[a].primitiveField());
    }

    scalarField xi(n_), chiCell(n_), cp(n_), cs(n_);

    forAll(alpha, celli)
    {
        for (label a = 0; a < n_; ++a)
        {
            cPhi[a][celli] = 0;
            cSigma[a][celli] = 0;
        }
        if (alpha[celli] < alphaMin_) continue;

        for (label a = 0; a < n_; ++a)
        {
            xi[a] = nodes_[a][celli];
            chiCell[a] = chi[a][celli];
        }

        bool solved;
        if (n_ == 2)
        {
            double cp2[2], cs2[2];
            solved = seg::dqmomSourcesTwoNode
            (
                xi[0], xi[1], chiCell[0], chiCell[1], cp2, cs2,
                collapseTolerance_
            );
            cp[0] = cp2[0]; cp[1] = cp2[1];
            cs[0] = cs2[0]; cs[1] = cs2[1];
        }
        else
        {
            solved = sourceSolver_->solve
            (
                xi.cdata(), chiCell.cdata(), cp.data(), cs.data()
            );
        }

        if (solved)
        {
            for (label a = 0; a < n_; ++a)
            {
                cPhi[a][celli] = alpha[celli]*cp[a];
                cSigma[a][celli] = alpha[celli]*cs[a];
            }
        }
    }
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::functionObjects::dqmomSegregation::transportOperator
(
    const volScalarField& psi,
    const scalarField& alpha1,
    const volScalarField::Internal& continuityError,
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField* DalphaFace
) const
{
    const word laplacianScheme("laplacian(Dalpha,dqmom)");

    // (alpha1 psi - alpha0 psi*)/dt + div(alphaPhi psi) - psi contErr
    //   - div(alpha_f D grad psi) = source
    // with contErr = (alpha1 - alpha0)/dt + div(alphaPhi): algebraically
    // alpha0 (psi - psi*)/dt + (inflow) (psi - psi_upwind) + ..., an
    // M-matrix for alpha0 >= 0 (hence the clipped phase fractions). The
    // implicit convection is upwind whatever the scheme: the scheme's
    // difference to upwind is an explicit (deferred) correction
    // (explicitSource), so that the rows of nearly empty cells keep
    // a positive diagonal
    const fv::gaussConvectionScheme<scalar> upwindConvection
    (
        mesh_,
        alphaPhi,
        tmp<surfaceInterpolationScheme<scalar>>
        (
            new upwind<scalar>(mesh_, alphaPhi)
        )
    );
    tmp<fvScalarMatrix> teqn
    (
        upwindConvection.fvmDiv(alphaPhi, psi)
      - fvm::Sp(continuityError, psi)
    );
    fvScalarMatrix& eqn = teqn.ref();

    if (DalphaFace)
    {
        eqn -= fvm::laplacian(*DalphaFace, psi, laplacianScheme);
    }

    // First-order implicit in time; the explicit part (psi*) is added by
    // solveTransport. The regularisation keeps the rows of the empty (air)
    // cells regular and is satisfied by sum_a phi_a = 1
    const scalar rDeltaT = 1.0/stepDeltaT_;
    eqn.diag() += rDeltaT*(alpha1 + alphaRegularisation_)*mesh_.V();

    return teqn;
}


void Foam::functionObjects::dqmomSegregation::transportPatchCoeffs
(
    const volScalarField& psi,
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField* DalphaFace,
    const label patchi,
    scalarField& internalCoeffs,
    scalarField& boundaryCoeffs
) const
{
    // The boundary terms of Gauss convection (upwind weights) and of the
    // Gauss Laplacian on a non-coupled patch, as transportOperator
    // assembles them; they depend on psi's patch values (fixedValue
    // inlets, inletOutlet reference values)
    const fvPatchScalarField& psf = psi.boundaryField()[patchi];
    const scalarField& patchFlux = alphaPhi.boundaryField()[patchi];
    const scalarField pw(pos0(patchFlux));

    internalCoeffs = patchFlux*psf.valueInternalCoeffs(pw);
    boundaryCoeffs = -patchFlux*psf.valueBoundaryCoeffs(pw);

    if (DalphaFace)
    {
        const scalarField pGamma
        (
            DalphaFace->boundaryField()[patchi]
           *mesh_.magSf().boundaryField()[patchi]
        );
        internalCoeffs -= pGamma*psf.gradientInternalCoeffs();
        boundaryCoeffs -= -pGamma*psf.gradientBoundaryCoeffs();
    }
}


bool Foam::functionObjects::dqmomSegregation::shareableOperator
(
    fvScalarMatrix& op,
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField* DalphaFace
) const
{
    // The explicit parts of the operator depend on the field: share it
    // only if there are none. Convection: implicit upwind (the scheme's
    // correction is added per field). Laplacian: its non-orthogonal
    // correction is round-off on an orthogonal mesh (the correction
    // vectors, ~ the non-orthogonality angle, below 1e-12).
    const scalar nonOrthogonality =
        max(mag(mesh_.nonOrthCorrectionVectors())).value();

    bool shareable =
        shareOperator_
     && (!DalphaFace || nonOrthogonality < 1e-12)
     && !op.faceFluxCorrectionPtr();

    // The patch coefficients must be those the schemes assembled
    const volScalarField& psi = op.psi();
    forAll(mesh_.boundary(), patchi)
    {
        if (!shareable) break;
        if (psi.boundaryField()[patchi].coupled()) continue;

        scalarField internal, boundary;
        transportPatchCoeffs
        (
            psi, alphaPhi, DalphaFace, patchi, internal, boundary
        );
        const scalarField& internal0 = op.internalCoeffs()[patchi];
        const scalarField& boundary0 = op.boundaryCoeffs()[patchi];
        forAll(internal, facei)
        {
            // Round-off of a reordered sum at most
            const scalar scale =
                SMALL
              + mag(internal0[facei]) + mag(boundary0[facei]);
            if
            (
                mag(internal[facei] - internal0[facei]) > 1e-12*scale
             || mag(boundary[facei] - boundary0[facei]) > 1e-12*scale
            )
            {
                shareable = false;
                break;
            }
        }
    }
    reduce(shareable, andOp<bool>());

    // The round-off non-orthogonal correction of the first field belongs
    // to no other
    if (shareable)
    {
        op.source() = Zero;
    }

    return shareable;
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::functionObjects::dqmomSegregation::sharedOperator
(
    const volScalarField& psi,
    const fvScalarMatrix& shared,
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField* DalphaFace,
    const bool withCoefficients
) const
{
    tmp<fvScalarMatrix> teqn(new fvScalarMatrix(psi, shared.dimensions()));
    fvScalarMatrix& eqn = teqn.ref();

    if (withCoefficients)
    {
        static_cast<lduMatrix&>(eqn) = shared;
    }

    forAll(mesh_.boundary(), patchi)
    {
        if (psi.boundaryField()[patchi].coupled())
        {
            // Interpolation weights and diffusivity only
            eqn.internalCoeffs()[patchi] = shared.internalCoeffs()[patchi];
            eqn.boundaryCoeffs()[patchi] = shared.boundaryCoeffs()[patchi];
        }
        else
        {
            transportPatchCoeffs
            (
                psi, alphaPhi, DalphaFace, patchi,
                eqn.internalCoeffs()[patchi], eqn.boundaryCoeffs()[patchi]
            );
        }
    }

    return teqn;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::functionObjects::dqmomSegregation::granularFlux
(
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField& alphaFace
) const
{
    // Upwind at the free surface: only faces between granular cells
    // (alpha_f = min(alpha_P, alpha_N) >= alphaMin) carry the deferred
    // correction, else the correction of a nearly empty cell, relative to
    // its tiny content, leaves its weights far outside [0, 1]
    tmp<surfaceScalarField> tflux(new surfaceScalarField("dqmomGranularFlux", alphaPhi));
    const scalar alphaMin = alphaMin_;
    auto granularOnly = [alphaMin](scalarField& flux, const scalarField& af)
    {
        forAll(flux, facei)
        {
            if (af[facei] < alphaMin) flux[facei] = 0;
        }
    };
    surfaceScalarField& flux = tflux.ref();
    granularOnly(flux.primitiveFieldRef(), alphaFace.primitiveField());
    forAll(flux.boundaryField(), patchi)
    {
        granularOnly
        (
            flux.boundaryFieldRef()[patchi],
            alphaFace.boundaryField()[patchi]
        );
    }
    return tflux;
}


Foam::tmp<Foam::scalarField>
Foam::functionObjects::dqmomSegregation::explicitSource
(
    const volScalarField& psi,
    const scalarField& source,
    const scalarField& timeCoeff,
    const fv::convectionScheme<scalar>* correctionScheme,
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField* granularFlux
) const
{
    // (alpha0 + regularisation) V/dt psi* + source V
    const scalarField& V = mesh_.V();
    tmp<scalarField> tb(timeCoeff*psi.primitiveField() + source*V);

    // minus the deferred correction: sum_f granular alphaPhi_f (psi_f -
    // psi_f,upwind) over each cell's faces, psi_f from div(<alphaPhi>,dqmom)
    // (zero on non-coupled patches, where both take the patch value)
    if (correctionScheme)
    {
        const surfaceScalarField correctionFlux
        (
            *granularFlux
           *(
                correctionScheme->interpolate(alphaPhi, psi)
              - upwind<scalar>(mesh_, alphaPhi).interpolate(psi)
            )
        );
        tb.ref() -= fvc::surfaceIntegrate(correctionFlux)().primitiveField()*V;
    }
    return tb;
}


void Foam::functionObjects::dqmomSegregation::advance
(
    const volScalarField& alphaOld,
    const surfaceScalarField& alphaPhi,
    const scalar deltaT
)
{
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);

    const volScalarField::Internal& alpha0 = alphaOld();
    stepDeltaT_ = deltaT;
    stepStartTime_ = mesh_.time().value() - deltaT;

    const bool withSigma = (method_ == methodType::dqmom);
    const bool segregating = (n_ > 1);
    const bool diffusing = !diffusivity_->isZero();
    const bool sources = withSigma && segregating && diffusing;

    // Sections of OpenFOAM's profiling (controlDict profiling): where
    // the function object's time goes
    addProfiling(prepare, "dqmomSegregation::prepare");

    // Start-of-step state, for the non-finite check
    List<scalarField> weights0(n_), sigmas0(withSigma ? n_ : 0);
    for (label a = 0; a < n_; ++a)
    {
        weights0[a] = weights_[a].primitiveField();
        if (withSigma) sigmas0[a] = sigmas_[a].primitiveField();
    }

    // The shear rate drives the segregation and a shear-scaled diffusivity
    const bool shearScaled = diffusing && diffusivity_->isShearScaled();
    const volScalarField* gammaDotPtr =
        (segregating || shearScaled) ? &updateShearRate() : nullptr;

    // A constant diffusivity enters as a number, a shear-scaled one as a
    // field
    tmp<volScalarField> tD;
    if (shearScaled)
    {
        tD = diffusivityField(*gammaDotPtr);
    }
    const volScalarField* DPtr = tD.valid() ? &tD() : nullptr;

    // Face phase fraction and node gradients of the start-of-step state,
    // shared by the sources and the first segregation sub-cycle
    tmp<surfaceScalarField> talphaFace0;
    if (segregating || sources || deferredCorrection_)
    {
        talphaFace0 = facePhaseFraction(alphaOld);
    }

    const bool limited = (segregationScheme_ != segregationSchemeType::upwind);
    PtrList<volVectorField> nodeGradients;
    if (sources || (segregating && limited && withSigma))
    {
        granularGradients(nodes_, talphaFace0(), nodeGradients);
    }

    endProfiling(prepare);

    // DQMOM sources from the start-of-step state (Eq. 18)
    addProfiling(sourcesSection, "dqmomSegregation::sources");
    List<scalarField> cPhi(n_, scalarField(mesh_.nCells(), Zero));
    List<scalarField> cSigma(withSigma ? n_ : 0, scalarField(mesh_.nCells(), Zero));
    if (sources)
    {
        dqmomSources(alphaOld, DPtr, nodeGradients, cPhi, cSigma);
    }

    endProfiling(sourcesSection);

    // Explicit segregation at the old phase fraction, with the face
    // coefficient kappa = alpha_f (gammaDot_f / c) (a_s & S_f)
    addProfiling(segregation, "dqmomSegregation::segregation");
    label nSub = 0;
    if (segregating)
    {
        const surfaceScalarField& alphaFace0 = talphaFace0();
        const surfaceScalarField& asSf = segregationAreaFlux();

        tmp<surfaceScalarField> tkappa(fvc::interpolate(*gammaDotPtr));
        surfaceScalarField& kappa = tkappa.ref();
        kappa.dimensions().reset(dimVolume/dimTime);

        auto faceCoefficient = [this](scalar a, scalar g, scalar s)
        {
            return a*g/c_*s;
        };

        scalarField& kf = kappa.primitiveFieldRef();
        forAll(kf, facei)
        {
            kf[facei] =
                faceCoefficient(alphaFace0[facei], kf[facei], asSf[facei]);
        }
        surfaceScalarField::Boundary& kb = kappa.boundaryFieldRef();
        forAll(kb, patchi)
        {
            scalarField& kp = kb[patchi];
            const scalarField& ap = alphaFace0.boundaryField()[patchi];
            const scalarField& sp = asSf.boundaryField()[patchi];
            forAll(kp, facei)
            {
                kp[facei] = faceCoefficient(ap[facei], kp[facei], sp[facei]);
            }
        }

        nSub = segregate(alpha0, alphaFace0, kappa, nodeGradients);
    }

    endProfiling(segregation);

    // Implicit bulk transport with the solver's phase flux, and diffusion.
    addProfiling(transportSection, "dqmomSegregation::transport");
    // Phase fractions clipped at zero: MULES undershoots (-1e-10) would
    // make the time derivative's coefficient negative.
    const scalarField alpha0c(max(alpha0.field(), scalar(0)));
    const scalarField alpha1c(max(alpha.primitiveField(), scalar(0)));
    volScalarField::Internal continuityError
    (
        IOobject
        (
            "dqmomContinuityError",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        fvc::div(alphaPhi)()
    );
    continuityError.field() += (alpha1c - alpha0c)/deltaT;

    tmp<surfaceScalarField> tDalphaFace;
    if (shearScaled)
    {
        tDalphaFace = facePhaseFraction(alpha)*fvc::interpolate(tD());
    }
    else if (diffusing)
    {
        tDalphaFace = facePhaseFraction(alpha);
        tDalphaFace.ref() *= dimensionedScalar
        (
            "D",
            dimArea/dimTime,
            diffusivity_->coefficient()
        );
    }

    const surfaceScalarField* DalphaFacePtr =
        tDalphaFace.valid() ? &tDalphaFace() : nullptr;

    // The weights and weighted nodes share the implicit operator (only
    // their patch values and sources differ): assembled once per step
    tmp<fvScalarMatrix> tshared
    (
        transportOperator
        (
            weights_[0], alpha1c, continuityError, alphaPhi, DalphaFacePtr
        )
    );
    const bool shared = shareableOperator(tshared.ref(), alphaPhi, DalphaFacePtr);

    // Patch types decide the coupled patches' coefficients
    auto samePatchTypes = [this](const volScalarField& psi)
    {
        forAll(psi.boundaryField(), patchi)
        {
            if
            (
                psi.boundaryField()[patchi].type()
             != weights_[0].boundaryField()[patchi].type()
            )
            {
                return false;
            }
        }
        return true;
    };

    // The transported fields with their sources
    UPtrList<volScalarField> fields(withSigma ? 2*n_ : n_);
    List<const scalarField*> fieldSources(fields.size());
    for (label a = 0; a < n_; ++a)
    {
        const label i = withSigma ? 2*a : a;
        fields.set(i, &weights_[a]);
        fieldSources[i] = &cPhi[a];
        if (withSigma)
        {
            fields.set(i + 1, &sigmas_[a]);
            fieldSources[i + 1] = &cSigma[a];
        }
    }

    // smoothSolver/GaussSeidel on the shared operator: all fields swept
    // together (fusedGaussSeidel.H)
    bool fused = shared;
    forAll(fields, i)
    {
        fused =
            fused
         && samePatchTypes(fields[i])
         && fusedGaussSeidel::selects
            (
                mesh_.solverDict(fields[i].select(false))
            );
    }

    // The explicit parts: time coefficient, and the deferred-correction
    // scheme and face fluxes, once per step for all fields
    const scalarField timeCoeff
    (
        (alpha0c + alphaRegularisation_)*mesh_.V()/stepDeltaT_
    );
    tmp<fv::convectionScheme<scalar>> tcorrectionScheme;
    tmp<surfaceScalarField> tgranularFlux;
    if (deferredCorrection_)
    {
        tcorrectionScheme = fv::convectionScheme<scalar>::New
        (
            mesh_,
            alphaPhi,
            mesh_.divScheme("div(" + alphaPhiName_ + ",dqmom)")
        );
        tgranularFlux = granularFlux(alphaPhi, talphaFace0());
    }
    auto explicitPart = [&](const label i)
    {
        return explicitSource
        (
            fields[i], *fieldSources[i], timeCoeff,
            tcorrectionScheme.valid() ? &tcorrectionScheme() : nullptr,
            alphaPhi,
            tgranularFlux.valid() ? &tgranularFlux() : nullptr
        );
    };

    if (fused)
    {
        PtrList<fvScalarMatrix> systems(fields.size());
        forAll(fields, i)
        {
            systems.set
            (
                i,
                sharedOperator
                (
                    fields[i], tshared(), alphaPhi, DalphaFacePtr, false
                ).ptr()
            );
            systems[i].source() += explicitPart(i);
        }
        fusedGaussSeidel::solve(tshared(), systems);
    }
    else
    {
        forAll(fields, i)
        {
            volScalarField& psi = fields[i];
            const tmp<scalarField> texplicit(explicitPart(i));
            tmp<fvScalarMatrix> teqn
            (
                shared && samePatchTypes(psi)
              ? sharedOperator(psi, tshared(), alphaPhi, DalphaFacePtr, true)
              : transportOperator
                (
                    psi, alpha1c, continuityError, alphaPhi, DalphaFacePtr
                )
            );
            teqn.ref().source() += texplicit();

            addProfiling(solve, "dqmomSegregation::transport::solve");
            teqn.ref().solve();
        }
    }

    endProfiling(transportSection);

    addProfiling(finish, "dqmomSegregation::finish");

    // The exact solution has sum_a phi_a = 1 (the summed equations hold
    // for 1); the solved one misses it by the linear solver's tolerance in
    // the bed and by the round-off relative to alpha in nearly empty cells
    // (alpha < alphaMin): project onto the sum, keeping the nodes (a change
    // of class volume of at most |sum - 1|, reported per step)
    scalar granularCorrection = 0;
    scalar emptyCellCorrection = 0;
    forAll(alpha, celli)
    {
        scalar sum = 0;
        for (label a = 0; a < n_; ++a)
        {
            sum += weights_[a][celli];
        }
        if (sum > 0)
        {
            scalar& correction =
                alpha[celli] < alphaMin_
              ? emptyCellCorrection
              : granularCorrection;
            correction = max(correction, mag(sum - 1));
            for (label a = 0; a < n_; ++a)
            {
                weights_[a][celli] /= sum;
                if (withSigma) sigmas_[a][celli] /= sum;
            }
        }
    }
    reduce(granularCorrection, maxOp<scalar>());
    reduce(emptyCellCorrection, maxOp<scalar>());
    for (label a = 0; a < n_; ++a)
    {
        weights_[a].correctBoundaryConditions();
        if (withSigma) sigmas_[a].correctBoundaryConditions();
    }

    {
        addProfiling(derived, "dqmomSegregation::finish::derivedFields");
        updateDerivedFields();
    }
    checkFinite(weights0, sigmas0);

    // Diagnostics: sum of the weights, their range, the nodes' range
    scalar sumError = 0;
    scalar wMin = GREAT;
    scalar wMax = -GREAT;
    label nodesOutside = 0;
    forAll(alpha, celli)
    {
        scalar s = 0;
        for (label a = 0; a < n_; ++a)
        {
            const scalar w = weights_[a][celli];
            s += w;
            wMin = min(wMin, w);
            wMax = max(wMax, w);
            const scalar xi = nodes_[a][celli];
            if
            (
                withSigma
             && (xi < dMin_*(1 - 1e-10) || xi > dMax_*(1 + 1e-10))
            )
            {
                ++nodesOutside;
            }
        }
        sumError = max(sumError, mag(s - 1));
    }
    reduce(sumError, maxOp<scalar>());
    reduce(wMin, minOp<scalar>());
    reduce(wMax, maxOp<scalar>());
    reduce(nodesOutside, sumOp<label>());

    Info<< type() << ' ' << name() << ": segregation Co " << segregationCo_
        << ", sub-cycles " << nSub
        << ", max|sum w - 1| " << sumError << ", w in [" << wMin << ", "
        << wMax << "], nodes outside the PSD range " << nodesOutside
        << ", renormalised granular cells by " << granularCorrection
        << ", near-empty cells by " << emptyCellCorrection
        << endl;

}


void Foam::functionObjects::dqmomSegregation::advancePending()
{
    if (intervalSteps_ == 0)
    {
        return;
    }

    // The mean phase flux of the interval: with alphaStart, the phase
    // continuity of the interval holds as that of each of its steps
    surfaceScalarField& alphaPhiMean = *alphaPhiSum_;
    alphaPhiMean /= dimensionedScalar("intervalTime", dimTime, intervalTime_);

    Info<< type() << ' ' << name() << ": population-balance step of "
        << intervalSteps_ << " time step(s), " << intervalTime_ << " s"
        << endl;

    advance(*alphaStart_, alphaPhiMean, intervalTime_);

    intervalSteps_ = 0;
    intervalTime_ = 0;
    alphaPhiSum_.reset();
    alphaStart_.reset();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::dqmomSegregation::execute()
{
    const Time& runTime = mesh_.time();
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    const surfaceScalarField& alphaPhi =
        mesh_.lookupObject<surfaceScalarField>(alphaPhiName_);
    const scalar deltaT = runTime.deltaTValue();

    if (transportInterval_ == 1)
    {
        advance(alpha.oldTime(), alphaPhi, deltaT);
    }
    else
    {
        // Accumulate the step: its phase flux times its length
        if (intervalSteps_ == 0)
        {
            alphaStart_.reset
            (
                new volScalarField("dqmomAlphaStart", alpha.oldTime())
            );
            alphaPhiSum_.reset
            (
                new surfaceScalarField("dqmomAlphaPhiSum", alphaPhi*runTime.deltaT())
            );
        }
        else
        {
            surfaceScalarField& sum = *alphaPhiSum_;
            sum.primitiveFieldRef() += deltaT*alphaPhi.primitiveField();
            forAll(sum.boundaryField(), patchi)
            {
                sum.boundaryFieldRef()[patchi] +=
                    deltaT*alphaPhi.boundaryField()[patchi];
            }
        }
        ++intervalSteps_;
        intervalTime_ += deltaT;

        // Written fields and the end state are those of the current time
        if
        (
            intervalSteps_ >= transportInterval_
         || runTime.writeTime()
         || runTime.value() >= runTime.endTime().value() - 0.5*deltaT
        )
        {
            advancePending();
        }
    }

    if (runTime.writeTime())
    {
        writeFields();
    }

    return true;
}


// ************************************************************************* //
