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

#include "inflowDistribution.H"
#include "seg/ranges.hpp"
#include "Tuple2.H"

#include "seg/psd.hpp"
#include "seg/quadrature.hpp"
#include "seg/errors.hpp"

#include <cmath>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::inflowDistribution::readPsd(const trackedDictionary& dict)
{
    const bool hasFile = dict.found("psdFile");
    const bool hasList = dict.found("psd");

    if (hasFile == hasList)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'psdFile' and 'psd': exactly one of them is required"
            << " (a CSV file diameter_mm,volume_fraction, or an inline list"
            << " ((diameter_m fraction) ...))" << exit(FatalIOError);
    }

    std::vector<double> d;
    std::vector<double> f;

    try
    {
        if (hasFile)
        {
            const fileName file(dict.get<fileName>("psdFile").expand());
            const seg::Psd psdMm(seg::Psd::readCsv(file));
            for (std::size_t i = 0; i < psdMm.size(); ++i)
            {
                d.push_back(1e-3*psdMm.diameters()[i]);
                f.push_back(psdMm.fractions()[i]);
            }
            Info<< "    PSD from " << file << ": " << d.size()
                << " classes" << endl;
        }
        else
        {
            const List<Tuple2<scalar, scalar>> list
            (
                dict.get<List<Tuple2<scalar, scalar>>>("psd")
            );
            for (const Tuple2<scalar, scalar>& c : list)
            {
                d.push_back(c.first());
                f.push_back(c.second());
            }
        }

        // Validates and renormalises
        const seg::Psd psd(d, f);

        diameters_ = scalarList(psd.diameters().begin(), psd.diameters().end());
        fractions_ = scalarList(psd.fractions().begin(), psd.fractions().end());
        dMin_ = psd.minDiameter();
        dMax_ = psd.maxDiameter();
        // every class a grain diameter of the core's range (as reduced1d
        // checks its --psd)
        seg::checkRange("d", dMin_, "class diameter");
        seg::checkRange("d", dMax_, "class diameter");
    }
    catch (const seg::InputError& err)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << (hasFile ? "psdFile" : "psd") << "': "
            << err.what() << exit(FatalIOError);
    }
}


void Foam::inflowDistribution::setQuadrature
(
    const trackedDictionary& dict,
    const label n
)
{
    const word psdEntry(dict.found("psdFile") ? "psdFile" : "psd");

    label distinct = 0;
    for (const scalar fi : fractions_)
    {
        if (fi > 0) ++distinct;
    }

    if (n > distinct)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nodes' " << n << ": more nodes than the "
            << distinct << " PSD classes with a non-zero fraction"
            << exit(FatalIOError);
    }

    std::vector<double> M(2*n);
    for (label k = 0; k < 2*n; ++k)
    {
        M[k] = 0;
        forAll(diameters_, i)
        {
            M[k] += fractions_[i]*std::pow(diameters_[i], k);
        }
    }

    try
    {
        const seg::Quadrature q = seg::wheeler(M, n);
        weights_.setSize(n);
        nodes_.setSize(n);
        for (label a = 0; a < n; ++a)
        {
            weights_[a] = q.weights[a];
            nodes_[a] = q.nodes[a];
        }
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << psdEntry << "': the PSD is not realizable by "
            << n << " nodes: " << err.what() << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::inflowDistribution::inflowDistribution
(
    const trackedDictionary& dict,
    const bool quadrature
)
:
    dMin_(0),
    dMax_(0)
{
    const label nodes =
        quadrature ? dict.getOrDefault<label>("nodes", 2) : 0;
    if (quadrature && (nodes < 1 || nodes > 5))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nodes' " << nodes << ": expected 1 to 5"
            << exit(FatalIOError);
    }

    readPsd(dict);

    if (nodes > 0)
    {
        setQuadrature(dict, nodes);
    }
    else
    {
        weights_ = fractions_;
        nodes_ = diameters_;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::inflowDistribution::meanDiameter() const
{
    scalar d = 0;
    scalar w = 0;
    forAll(weights_, a)
    {
        d += weights_[a]*nodes_[a];
        w += weights_[a];
    }
    return d/w;
}


// ************************************************************************* //
