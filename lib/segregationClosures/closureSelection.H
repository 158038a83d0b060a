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
    Foam::selectClosure (function template)

Group
    grpSegregationClosures

Description
    The user syntax shared by the segregation closures' selectors: the
    entry <entry> of the function object's dictionary is either a type name
    (coefficients at the top level of that dictionary) or a dictionary with
    'type' and the coefficients; absent, the default type. An unknown type
    is a FatalIOError naming the entry and listing the valid types.

\*---------------------------------------------------------------------------*/

#ifndef closureSelection_H
#define closureSelection_H

#include "trackedDictionary.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The constructor of the closure selected by dict's 'entry' and the view
//  of its coefficients (modelDict: dict itself, or the entry's dictionary)
template<class ConstructorTable>
typename ConstructorTable::mapped_type selectClosure
(
    const trackedDictionary& dict,
    const word& entry,
    const word& defaultType,
    const ConstructorTable& table,
    trackedDictionary& modelDict
)
{
    const dictionary* subDict = dict.findDict(entry);
    const word modelType
    (
        subDict
      ? subDict->get<word>("type")
      : dict.getOrDefault<word>(entry, defaultType)
    );
    modelDict = subDict ? trackedDictionary(*subDict) : dict;

    auto cstrIter = table.cfind(modelType);
    if (!cstrIter.found())
    {
        OStringStream valid;
        for (const word& name : table.sortedToc())
        {
            valid << (valid.str().empty() ? "" : ", ") << name;
        }
        FatalIOErrorInFunction(dict)
            << "Entry '" << entry << "': unknown type '" << modelType
            << "'; valid types: " << valid.str().c_str() << exit(FatalIOError);
    }
    return cstrIter();
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
