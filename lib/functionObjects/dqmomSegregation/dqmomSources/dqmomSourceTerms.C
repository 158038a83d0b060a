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

#include "dqmomSourceTerms.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dqmomSourceTerms::dqmomSourceTerms
(
    const trackedDictionary& dict,
    const label nNodes,
    const scalar alphaMin
)
:
    n_(nNodes),
    alphaMin_(alphaMin),
    collapseTolerance_
    (
        dict.getOrDefault<scalar>
        (
            "collapseTolerance",
            seg::defaultCollapseTolerance
        )
    )
{
    if (!(collapseTolerance_ > 0 && collapseTolerance_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'collapseTolerance' " << collapseTolerance_
            << ": expected 0 < collapseTolerance < 1" << exit(FatalIOError);
    }
    if (n_ > 2)
    {
        solver_.reset(new seg::DqmomSourceSolver(n_, collapseTolerance_));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dqmomSourceTerms::compute
(
    const volScalarField& alpha,
    const volScalarField* D,
    const scalar Duniform,
    const PtrList<volScalarField>& weights,
    const PtrList<volScalarField>& nodes,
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
            chi[a] = D->primitiveField()*weights[a].primitiveField();
        }
        else
        {
            chi[a] = Duniform*weights[a].primitiveField();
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
            xi[a] = nodes[a][celli];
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
            solved = solver_->solve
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


// ************************************************************************* //
