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

#include "segregationDirection.H"
#include "closureSelection.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(segregationDirection, 0);
    defineRunTimeSelectionTable(segregationDirection, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::segregationDirection::segregationDirection(const fvMesh& mesh)
:
    mesh_(mesh)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::segregationDirection> Foam::segregationDirection::New
(
    const fvMesh& mesh,
    const trackedDictionary& dict
)
{
    if (!dict.found("segregationDirection"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'segregationDirection' is required: chute (the paper's"
            << " planar chute: gravity reflected in the base), gravity"
            << " (against g, any geometry) or pressureGradient (against"
            << " grad(p)/rho, any geometry)" << exit(FatalIOError);
    }
    trackedDictionary modelDict(dict);
    auto cstr = selectClosure
    (
        dict, "segregationDirection", "chute",
        *dictionaryConstructorTablePtr_, modelDict
    );
    return autoPtr<segregationDirection>(cstr(mesh, modelDict));
}


// ************************************************************************* //
