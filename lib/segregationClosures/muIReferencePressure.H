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

Function
    Foam::muIReferencePressure

Group
    grpSegregationClosures

Description
    The ambient pressure pRef of the muI viscosity model (the granular
    pressure is p - pRef) from constant/transportProperties, which
    interFoam's mixture registers as an IOdictionary: of the phase named,
    or of the first muI phase when the name is empty. Shared by
    dqmomSegregation's pRef check and dragCoefficient power's default.

SourceFiles
    muIReferencePressure.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef muIReferencePressure_H
#define muIReferencePressure_H

#include "IOdictionary.H"
#include "dimensionedScalar.H"
#include "objectRegistry.H"

namespace Foam
{

//- pRef [Pa] of the muI phase (any muI phase if phaseName is empty) into
//  pRef; false when transportProperties has no such phase
inline bool muIReferencePressure
(
    const objectRegistry& db,
    const word& phaseName,
    scalar& pRef
)
{
    if (!db.foundObject<IOdictionary>("transportProperties"))
    {
        return false;
    }
    const dictionary& transport =
        db.lookupObject<IOdictionary>("transportProperties");
    for (const entry& e : transport)
    {
        if
        (
            e.isDict()
         && (phaseName.empty() || e.keyword() == phaseName)
         && e.dict().getOrDefault<word>("transportModel", word::null) == "muI"
        )
        {
            pRef = dimensionedScalar
            (
                "pRef", dimPressure, e.dict().optionalSubDict("muICoeffs")
            ).value();
            return true;
        }
    }
    return false;
}

} // End namespace Foam

#endif

// ************************************************************************* //
