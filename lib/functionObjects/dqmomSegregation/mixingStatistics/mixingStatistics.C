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

#include "mixingStatistics.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::mixingStatistics::csvHeader(const wordList& memberNames)
{
    string h("t_s,granularVolume_m3,dMeanMean_mm,segregationIndex");
    for (const word& m : memberNames)
    {
        h += ",volume_" + m + "_m3";
    }
    for (const word& m : memberNames)
    {
        h += ",lacey_" + m;
    }
    return h;
}


Foam::mixingStatistics::row Foam::mixingStatistics::compute
(
    const fvMesh& mesh,
    const volScalarField& alpha,
    const PtrList<volScalarField>& weights,
    const volScalarField& dMean,
    const scalar alphaMin
)
{
    const label n = weights.size();
    const scalarField& V = mesh.V();
    const scalarField& a = alpha.primitiveField();
    const scalarField& d = dMean.primitiveField();

    row r;
    r.volumes.setSize(n, Zero);
    r.lacey.setSize(n, Zero);

    // First pass: volumes (all cells), the granular cells' weight sums
    scalar omegaSum = 0, omegaD = 0;
    scalarList omegaW(n, Zero);
    forAll(a, celli)
    {
        const scalar granular = a[celli]*V[celli];
        for (label k = 0; k < n; ++k)
        {
            r.volumes[k] += granular*weights[k][celli];
        }
        if (a[celli] >= alphaMin)
        {
            omegaSum += granular;
            omegaD += granular*d[celli];
            for (label k = 0; k < n; ++k)
            {
                omegaW[k] += granular*weights[k][celli];
            }
        }
    }
    reduce(omegaSum, sumOp<scalar>());
    reduce(omegaD, sumOp<scalar>());
    for (label k = 0; k < n; ++k)
    {
        reduce(r.volumes[k], sumOp<scalar>());
        reduce(omegaW[k], sumOp<scalar>());
        r.granularVolume += r.volumes[k];
    }
    if (!(omegaSum > 0))
    {
        r.lacey = 1;
        return r;
    }
    r.meanDiameter = omegaD/omegaSum;
    scalarList p(n);
    for (label k = 0; k < n; ++k)
    {
        p[k] = omegaW[k]/omegaSum;
    }

    // Second pass: the variances about the means (no cancellation)
    scalar varD = 0;
    scalarList varW(n, Zero);
    forAll(a, celli)
    {
        if (a[celli] >= alphaMin)
        {
            const scalar granular = a[celli]*V[celli];
            varD += granular*sqr(d[celli] - r.meanDiameter);
            for (label k = 0; k < n; ++k)
            {
                varW[k] += granular*sqr(weights[k][celli] - p[k]);
            }
        }
    }
    reduce(varD, sumOp<scalar>());
    r.segregationIndex =
        r.meanDiameter > 0 ? std::sqrt(varD/omegaSum)/r.meanDiameter : 0;
    for (label k = 0; k < n; ++k)
    {
        reduce(varW[k], sumOp<scalar>());
        const scalar segregated = p[k]*(1 - p[k]);
        r.lacey[k] = segregated > 0 ? 1 - varW[k]/omegaSum/segregated : 1;
    }
    return r;
}


void Foam::mixingStatistics::write
(
    OFstream* os,
    const scalar t,
    const row& r,
    const label precision
)
{
    if (!os)
    {
        return;
    }
    OFstream& f = *os;
    f.width(0);
    f.precision(precision);
    f << t << ',' << r.granularVolume << ',' << 1e3*r.meanDiameter << ','
        << r.segregationIndex;
    for (const scalar v : r.volumes)
    {
        f << ',' << v;
    }
    for (const scalar m : r.lacey)
    {
        f << ',' << m;
    }
    f << endl;
}


// ************************************************************************* //
