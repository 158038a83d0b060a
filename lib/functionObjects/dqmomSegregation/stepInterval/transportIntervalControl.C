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

#include "transportIntervalControl.H"
#include "fvMesh.H"
#include "IOstreams.H"

#include <iomanip>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::transportIntervalControl::stateName
(
    "transportIntervalBudget"
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::transportIntervalControl::transportIntervalControl()
:
    adaptive_(false),
    maxSteps_(1),
    maxCo_(0.5),
    maxLag_(1e-3),
    budget_(0),
    lastCo_(0),
    lastDi_(0),
    lastLag_(0)
{}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

// A value as the user would write it (the streams' precision is the
// case's writePrecision: -0.1 would read -0.10000000000000001)
std::string text(const Foam::scalar value)
{
    std::ostringstream os;
    os << value;
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::transportIntervalControl::diffusionNumber
(
    const fvMesh& mesh,
    const volScalarField& alpha,
    const scalar alphaMin,
    const volScalarField* DPtr,
    const scalar D,
    const scalar T
)
{
    if (diffusionGeometry_.size() != mesh.nCells())
    {
        // The mesh is static: sum_f |S_f| deltaCoeff_f/(2 V) once
        scalarField& g = diffusionGeometry_;
        g.setSize(mesh.nCells());
        g = Zero;
        const surfaceScalarField& delta = mesh.deltaCoeffs();
        const surfaceScalarField& magSf = mesh.magSf();
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(nei, facei)
        {
            const scalar a = magSf[facei]*delta[facei];
            g[own[facei]] += a;
            g[nei[facei]] += a;
        }
        forAll(mesh.boundary(), patchi)
        {
            // Coupled faces (cyclic, processor) diffuse like internal ones
            if (!mesh.boundary()[patchi].coupled()) continue;
            const labelUList& cells = mesh.boundary()[patchi].faceCells();
            const scalarField& ap = magSf.boundaryField()[patchi];
            const scalarField& dp = delta.boundaryField()[patchi];
            forAll(cells, facei)
            {
                g[cells[facei]] += ap[facei]*dp[facei];
            }
        }
        g /= 2*mesh.V().field();
    }

    scalar Di = 0;
    forAll(alpha, celli)
    {
        if (alpha[celli] > alphaMin)
        {
            const scalar Dc = DPtr ? (*DPtr)[celli] : D;
            Di = max(Di, Dc*diffusionGeometry_[celli]);
        }
    }
    return T*returnReduce(Di, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::transportIntervalControl::read(const trackedDictionary& tracked)
{
    const char* what = "auto or a number of flow time steps >= 1";
    adaptive_ = false;
    maxSteps_ = 1;

    // the keys are recorded through the view (known entries); the token
    // parsing needs the dictionary itself
    tracked.found("transportInterval");
    const dictionary& dict = tracked.dict();
    const entry* ePtr = dict.findEntry("transportInterval", keyType::LITERAL);
    if (ePtr)
    {
        if (!ePtr->isStream())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'transportInterval' is a dictionary: expected "
                << what << exit(FatalIOError);
        }
        ITstream& is = ePtr->stream();
        const token t(is);
        if (t.isWord() && t.wordToken() == "auto" && !is.nRemainingTokens())
        {
            adaptive_ = true;
        }
        else if (t.isLabel() && t.labelToken() >= 1 && !is.nRemainingTokens())
        {
            maxSteps_ = t.labelToken();
        }
        else
        {
            const std::string given =
                (is.size() == 1 && t.isWord()) ? std::string(t.wordToken())
              : (is.size() == 1 && t.isNumber()) ? text(t.number())
              : is.toString();
            FatalIOErrorInFunction(dict)
                << "Entry 'transportInterval' " << given.c_str()
                << ": expected " << what << exit(FatalIOError);
        }
    }

    if (!adaptive_)
    {
        wordList ignored;
        for
        (
            const char* key
          : {"maxIntervalCo", "maxDMeanLag", "maxTransportInterval"}
        )
        {
            // recorded: this warning says why they are ignored
            if (tracked.found(key)) ignored.append(key);
        }
        if (ignored.size())
        {
            IOWarningInFunction(dict)
                << "Entries " << ignored << " ignored: they bound"
                << " transportInterval auto, not transportInterval "
                << maxSteps_ << endl;
        }
        return;
    }

    maxCo_ = tracked.getOrDefault<scalar>("maxIntervalCo", 0.5);
    if (!(maxCo_ > 0 && maxCo_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxIntervalCo' " << text(maxCo_).c_str() << ": expected a Courant"
            << " number in (0, 1]" << exit(FatalIOError);
    }
    maxLag_ = tracked.getOrDefault<scalar>("maxDMeanLag", 1e-3);
    if (!(maxLag_ > 0 && maxLag_ <= 0.1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxDMeanLag' " << text(maxLag_).c_str() << ": expected a relative"
            << " change of dMean in (0, 0.1]" << exit(FatalIOError);
    }
    maxSteps_ = tracked.getOrDefault<label>("maxTransportInterval", 20);
    if (maxSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxTransportInterval' " << maxSteps_ << ": expected a"
            << " number of flow time steps >= 1" << exit(FatalIOError);
    }
}


bool Foam::transportIntervalControl::due
(
    const transportIntervalAccumulator& pending,
    const scalar deltaT
) const
{
    if (pending.steps() >= maxSteps_)
    {
        return true;
    }
    // The longest run of whole flow steps within the budget (a relative
    // 1e-6 for the round-off of the summed steps)
    return adaptive_ && pending.time() + deltaT > budget_*(1 + 1e-6);
}


void Foam::transportIntervalControl::update
(
    const fvMesh& mesh,
    const volScalarField& alpha,
    const scalar alphaMin,
    const volScalarField* DPtr,
    const scalar D,
    const scalarField& dMeanOld,
    const scalarField& dMeanNew,
    const scalar Co,
    const scalar T
)
{
    lastCo_ = Co;
    lastDi_ =
        (DPtr || D > 0) ? diffusionNumber(mesh, alpha, alphaMin, DPtr, D, T) : 0;

    // The lag mu(I) sees, in the bed
    scalar lag = 0;
    forAll(dMeanNew, celli)
    {
        if (alpha[celli] >= 0.5 && dMeanOld[celli] > 0)
        {
            lag = max(lag, mag(dMeanNew[celli] - dMeanOld[celli])/dMeanOld[celli]);
        }
    }
    lastLag_ = returnReduce(lag, maxOp<scalar>());

    // Growth by at most 2: from this step's length, or from the budget
    // when an output cut the step short (then T < budget, and the budget
    // at most that of maxSteps_ current flow steps)
    const scalar deltaT = mesh.time().deltaTValue();
    scalar next = 2*max(T, min(budget_, maxSteps_*deltaT));
    if (lastCo_ + lastDi_ > 0)
    {
        next = min(next, maxCo_*T/(lastCo_ + lastDi_));
    }
    if (lastLag_ > 0)
    {
        next = min(next, maxLag_*T/lastLag_);
    }
    budget_ = next;
}


void Foam::transportIntervalControl::readState(const dictionary& state)
{
    string text;
    if (adaptive_ && state.readIfPresent(stateName, text))
    {
        budget_ = readScalar(text);
        Info<< "    transportInterval auto: next population-balance step"
            << " within " << budget_ << " s (from the restart time's state)"
            << endl;
    }
}


void Foam::transportIntervalControl::writeState(dictionary& state) const
{
    if (adaptive_)
    {
        // 17 digits: the restart's budget is the uninterrupted run's
        std::ostringstream os;
        os << std::setprecision(17) << budget_;
        state.set(stateName, string(os.str()));
    }
}


Foam::string Foam::transportIntervalControl::description() const
{
    std::ostringstream os;
    if (adaptive_)
    {
        os  << "auto (maxIntervalCo " << maxCo_ << ", maxDMeanLag " << maxLag_
            << ", maxTransportInterval " << maxSteps_ << " time steps)";
    }
    else
    {
        os  << maxSteps_ << " time step(s)";
    }
    return os.str();
}


Foam::string Foam::transportIntervalControl::report() const
{
    std::ostringstream os;
    os  << "segregation Co " << lastCo_ << " + diffusion number " << lastDi_
        << ", dMean lag " << lastLag_ << "; next step within " << budget_
        << " s, at most " << maxSteps_ << " time steps";
    return os.str();
}


// ************************************************************************* //
