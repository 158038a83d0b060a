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

#include "segregationVelocity.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(segregationVelocity, 0);
    defineRunTimeSelectionTable(segregationVelocity, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationVelocity::segregationVelocity
(
    std::unique_ptr<seg::SegregationVelocityModel> model
)
:
    model_(std::move(model))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volScalarField& Foam::segregationVelocity::scaleMoment
(
    const PtrList<volScalarField>& weights,
    const PtrList<volScalarField>& nodes,
    const PtrList<volScalarField>& moments
)
{
    const label q = scaleMomentOrder();
    if (q == 0 || q == 1)
    {
        return moments[q];
    }

    if (!scaleMoment_)
    {
        // The patch types of the moments (coupled on constraint patches)
        scaleMoment_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    IOobject::groupName("M", "scale"),
                    moments[0].time().timeName(),
                    moments[0].db(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                moments[0]
            )
        );
        scaleMoment_->dimensions().reset(pow(dimLength, q));
    }
    volScalarField& M = *scaleMoment_;

    // sum_b phi_b xi_b^q, the core's own definition cell by cell
    const label n = weights.size();
    List<scalar> xi(n), phi(n);
    scalarField& Mc = M.primitiveFieldRef();
    forAll(Mc, celli)
    {
        for (label b = 0; b < n; ++b)
        {
            xi[b] = nodes[b][celli];
            phi[b] = weights[b][celli];
        }
        Mc[celli] = model_->scaleMoment(xi.cdata(), phi.cdata(), n);
    }

    const fvMesh& mesh = M.mesh();
    forAll(mesh.boundary(), patchi)
    {
        if (mesh.boundary()[patchi].coupled()) continue;

        scalarField Mp(mesh.boundary()[patchi].size());
        forAll(Mp, facei)
        {
            for (label b = 0; b < n; ++b)
            {
                xi[b] = nodes[b].boundaryField()[patchi][facei];
                phi[b] = weights[b].boundaryField()[patchi][facei];
            }
            Mp[facei] = model_->scaleMoment(xi.cdata(), phi.cdata(), n);
        }
        M.boundaryFieldRef()[patchi] == Mp;
    }
    M.correctBoundaryConditions();

    return M;
}


// ************************************************************************* //
