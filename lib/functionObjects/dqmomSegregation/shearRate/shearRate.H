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
    Foam::shearRate

Group
    grpSolversFunctionObjects

Description
    The shear rate of a velocity field (the paper's Eq. 9),
    \f[
        \dot\gamma = \sqrt{2\, \tens S : \tens S}
                   = \sqrt{2}\, |\symm(\grad \vec u)|,
    \f]
    cell by cell and on the patches from the Gauss gradient of U, into a
    field kept between steps (no temporary symmetric-tensor fields).

References
    \verbatim
    Volpato et al. CFD-PBE coupled model for size-driven segregation in
        polydisperse granular flows (the project's specification; its text
        gives no journal or year), Eq. 9.
    \endverbatim

SourceFiles
    shearRate.C

\*---------------------------------------------------------------------------*/

#ifndef shearRate_H
#define shearRate_H

#include "volFields.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class shearRate Declaration
\*---------------------------------------------------------------------------*/

class shearRate
{
    // Private Data

        //- sqrt(2)|symm(grad U)| [1/s]
        std::unique_ptr<volScalarField> gammaDot_;


public:

    // Member Functions

        //- Update from U and return the shear rate [1/s]
        const volScalarField& update(const volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
