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

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::segregationFluxScheme::limiterType>
Foam::segregationFluxScheme::limiterTypeNames
({
    { limiterType::upwind, "upwind" },
    { limiterType::vanLeer, "vanLeer" },
    { limiterType::Minmod, "Minmod" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::segregationFluxScheme::readLimiter(const trackedDictionary& dict)
{
    const word entry("segregationScheme");
    if (dict.found(entry))
    {
        const word name(dict.get<word>(entry));
        if (!limiterTypeNames.found(name))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << entry << "' " << name << ": expected one of "
                << limiterTypeNames << exit(FatalIOError);
        }
        limiter_ = limiterTypeNames[name];
        return;
    }

    // The original form, 'Gauss <limiter>' as the divSchemes entry
    // div(segregation,dqmom)
    const word schemeName("div(segregation,dqmom)");
    ITstream& is = mesh_.divScheme(schemeName);
    const word gauss(is);
    const word limiterName(is);
    is.rewind();
    if (gauss != "Gauss" || !limiterTypeNames.found(limiterName))
    {
        FatalIOErrorInFunction(mesh_.schemesDict())
            << "Entry divSchemes/" << schemeName << ": expected Gauss "
            << limiterTypeNames << ", found '" << gauss << ' '
            << limiterName << "' (or give " << entry << " in the function"
            << " object's dictionary)" << exit(FatalIOError);
    }
    limiter_ = limiterTypeNames[limiterName];
}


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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationFluxScheme::segregationFluxScheme
(
    const fvMesh& mesh,
    const trackedDictionary& dict,
    const granularFaces& granular
)
:
    mesh_(mesh),
    granular_(granular),
    limiter_(limiterType::upwind),
    maxCo_(dict.getOrDefault<scalar>("maxSegregationCo", 0.5)),
    Co_(0),
    maxSubCycles_
    (
        dict.getOrDefault<label>("maxSegregationSubCycles", 1000)
    ),
    minDrag_(0)
{
    readLimiter(dict);

    if (maxSubCycles_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxSegregationSubCycles' " << maxSubCycles_
            << ": expected a number of sub-cycles >= 1" << exit(FatalIOError);
    }

    if (!(maxCo_ > 0 && maxCo_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxSegregationCo' " << maxCo_
            << ": expected 0 < maxSegregationCo <= 1" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::segregationFluxScheme::segregate
(
    const volScalarField::Internal& alpha0,
    const surfaceScalarField& alphaFace0,
    const surfaceScalarField& kappa,
    const scalar deltaT,
    segregationVelocity& velocity,
    sizeDistributionFields& fields,
    PtrList<volVectorField>& nodeGradients
)
{
    const label n = fields.size();
    const bool withSigma = fields.withSigma();
    const bool limited = this->limited();
    const scalarField& V = mesh_.V();
    const label nCells = mesh_.nCells();
    PtrList<volScalarField>& phi = fields.weights();
    PtrList<volScalarField>& sigma = fields.sigmas();

    List<scalarField> weightRates(n, scalarField(nCells));
    List<scalarField> sigmaRates(withSigma ? n : 0, scalarField(nCells));
    List<scalarField> outflow(n, scalarField(nCells));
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
            granular_.gradients(phi, alphaFace0, gradW);
            if (withSigma && (sub > 0 || nodeGradients.size() != n))
            {
                granular_.gradients(fields.nodes(), alphaFace0, nodeGradients);
            }
        }

        rates
        (
            kappa,
            velocity,
            fields,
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
            Co_ = Co;

            // A bound before the count: a tiny c gives millions of
            // sub-cycles or overflows the label (NaN or inf fails too)
            if (!(Co <= maxCo_*maxSubCycles_))
            {
                FatalErrorInFunction
                    << "Segregation Courant number " << Co << " at time "
                    << mesh_.time().timeName() << " (time step " << deltaT
                    << " s) needs more than maxSegregationSubCycles "
                    << maxSubCycles_ << " sub-cycles of maxSegregationCo "
                    << maxCo_ << ": the drag coefficient c (dragCoefficient,"
                    << " smallest face value " << minDrag_ << " s^-2) is too"
                    << " small for this flow (segregation velocity ~ 1/c);"
                    << " check c (the documented example uses 6e4), or raise"
                    << " maxSegregationSubCycles / reduce the time step"
                    << exit(FatalError);
            }

            nSub = max(1, label(std::ceil(Co/maxCo_)));
            dt = deltaT/nSub;
        }

        forAll(V, celli)
        {
            if (!(alpha0[celli] > VSMALL)) continue;

            const scalar f = dt/(alpha0[celli]*V[celli]);
            for (label a = 0; a < n; ++a)
            {
                phi[a][celli] += f*weightRates[a][celli];
                if (withSigma) sigma[a][celli] += f*sigmaRates[a][celli];
            }
        }

        fields.correctTransported();

        // The next sub-cycle needs the nodes and M1 of the new state; after
        // the last one the bulk transport needs neither (the caller updates
        // them at the end of the step)
        if (sub + 1 < nSub)
        {
            fields.updateDerived();
        }
    }

    return nSub;
}


// ************************************************************************* //
