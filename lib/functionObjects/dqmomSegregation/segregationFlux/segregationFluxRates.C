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

\*---------------------------------------------------------------------------*/

#include "segregationFluxScheme.H"
#include "granularFaces.H"
#include "segregationVelocity.H"
#include "sizeDistributionFields.H"
#include "fvc.H"

#include <cmath>


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

// The face rates of one sub-cycle (segregationFluxScheme.H: rates), in a
// file of its own to keep each file of the function object short
void Foam::segregationFluxScheme::rates
(
    const surfaceScalarField& kappa,
    segregationVelocity& velocity,
    const sizeDistributionFields& fields,
    const PtrList<volVectorField>& gradW,
    const PtrList<volVectorField>& gradX,
    List<scalarField>& weightRates,
    List<scalarField>& sigmaRates,
    List<scalarField>& outflow,
    scalarField& maxRelativeOutflow
) const
{
    const label n = fields.size();
    const bool withSigma = fields.withSigma();
    const bool limited = this->limited();
    const PtrList<volScalarField>& phi = fields.weights();
    const PtrList<volScalarField>& xi = fields.nodes();

    // The mixture moment M_q of the closure's scale 1/M_q
    const volScalarField& Mq =
        velocity.scaleMoment(phi, xi, fields.moments());

    // Outflow of each node from each cell [m^3/s], for the Courant number
    for (label a = 0; a < n; ++a)
    {
        weightRates[a] = 0;
        if (withSigma) sigmaRates[a] = 0;
        outflow[a] = 0;
    }

    // TVD limiter psi(r), psi <= 2r and <= 2
    const limiterType scheme = limiter_;
    auto limiter = [scheme](scalar r)
    {
        if (scheme == limiterType::vanLeer)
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
    scalarField wP(n), wN(n), xP(n), xN(n);
    scalarField wPf(n), wNf(n), xPf(n), xNf(n);
    scalarField Fw(n), Fs(n), outP(n), outN(n);

    // Pair exchange G_ab = k_f K(xi_a, xi_b)_f / Mq_f phi_a phi_b with each
    // node taken from the side it leaves; Fw[a] is the flux of alpha phi_a
    // from P to N, Fs[a] that of alpha sigma_a.
    auto faceFluxes = [&](scalar k, scalar Mqf, scalar lambda)
    {
        Fw = 0;
        Fs = 0;
        outP = 0;
        outN = 0;
        for (label a = 0; a < n; ++a)
        {
            const scalar xa = lambda*xP[a] + (1 - lambda)*xN[a];
            for (label b = a + 1; b < n; ++b)
            {
                const scalar xb = lambda*xP[b] + (1 - lambda)*xN[b];
                const scalar cab = k*velocity.pairKernel(xa, xb)/Mqf;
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
    List<vector> gWN(n, Zero), gXN(n, Zero);

    auto setFaceValues = [&](const vector& d, label P)
    {
        for (label a = 0; a < n; ++a)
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
        for (label a = 0; a < n; ++a)
        {
            wP[a] = phi[a][P];
            wN[a] = phi[a][N];
            xP[a] = xi[a][P];
            xN[a] = xi[a][N];
            if (limited)
            {
                gWN[a] = gradW[a][N];
                if (withSigma) gXN[a] = gradX[a][N];
            }
        }
        setFaceValues(C[N] - C[P], P);

        const scalar lambda = weights[facei];
        const scalar Mqf = lambda*Mq[P] + (1 - lambda)*Mq[N];

        faceFluxes(k, Mqf, lambda);

        for (label a = 0; a < n; ++a)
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

        List<scalarField> wNb(n), xNb(n);
        List<vectorField> gWNb(limited ? n : 0), gXNb(limited ? n : 0);
        for (label a = 0; a < n; ++a)
        {
            wNb[a] = phi[a].boundaryField()[patchi].patchNeighbourField();
            xNb[a] = xi[a].boundaryField()[patchi].patchNeighbourField();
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
        const scalarField MqNb(Mq.boundaryField()[patchi].patchNeighbourField());

        forAll(faceCells, facei)
        {
            const scalar k = kp[facei];
            if (k == 0) continue;

            const label P = faceCells[facei];
            for (label a = 0; a < n; ++a)
            {
                wP[a] = phi[a][P];
                wN[a] = wNb[a][facei];
                xP[a] = xi[a][P];
                xN[a] = xNb[a][facei];
                if (limited)
                {
                    gWN[a] = gWNb[a][facei];
                    gXN[a] = gXNb[a][facei];
                }
            }
            setFaceValues(delta[facei], P);

            const scalar lambda = lambdap[facei];
            const scalar Mqf = lambda*Mq[P] + (1 - lambda)*MqNb[facei];

            faceFluxes(k, Mqf, lambda);

            for (label a = 0; a < n; ++a)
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
    for (label a = 0; a < n; ++a)
    {
        forAll(maxRelativeOutflow, celli)
        {
            const scalar w = phi[a][celli];
            if (w > VSMALL)
            {
                maxRelativeOutflow[celli] =
                    max(maxRelativeOutflow[celli], outflow[a][celli]/w);
            }
        }
    }
}


// ************************************************************************* //
