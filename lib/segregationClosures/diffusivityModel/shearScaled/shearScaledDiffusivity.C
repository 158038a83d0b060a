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

#include "shearScaledDiffusivity.H"
#include "addToRunTimeSelectionTable.H"
#include "rangedEntry.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace diffusivityModels
{
    defineTypeNameAndDebug(shearScaled, 0);
    addToRunTimeSelectionTable(diffusivityModel, shearScaled, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::diffusivityModels::shearScaled::shearScaled(const trackedDictionary& dict)
:
    diffusivityModel
    (
        seg::Diffusivity::shearScaled
        (
            readRanged(dict, "a"),
            readRanged(dict, "D0", 0)
        )
    )
{
    Info<< "    diffusivity shearScaled D = " << model_->coefficient()
        << " gammaDot dMean^2 + " << model_->floor() << " m^2/s" << endl;
}

// ************************************************************************* //
