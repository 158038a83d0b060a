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
    Foam::trackedDictionary

Group
    grpSegregationClosures

Description
    A read-only view of a dictionary that records every keyword asked for
    through it (get, getOrDefault, getCheck, found, isDict, findDict,
    subDict), present or not: the entries that the code reading the
    dictionary knows. dqmomSegregation hands one view of its dictionary to
    read(), its closures and its parts, then compares the dictionary's
    keywords with the record (checkKnownEntries): a new closure coefficient
    read through the view is a known entry without a second edit.

    OpenFOAM's dictionary has no virtual look-up to intercept, hence a view
    rather than a derived dictionary. It converts to the dictionary for
    FatalIOError and for OpenFOAM's own readers; what those read is not
    recorded, so read the entries of this library through the view.

    A view constructed from a plain dictionary records nothing, and a view
    of a sub-dictionary (subDict, findDict) records nothing: only the
    keywords at the level of the view are checked.

Note
    The view keeps pointers to the dictionary and the record: it must not
    outlive them (the parts read their entries in their constructors and do
    not keep the view).

SourceFiles
    trackedDictionary.H

\*---------------------------------------------------------------------------*/

#ifndef trackedDictionary_H
#define trackedDictionary_H

#include "dictionary.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class trackedDictionary Declaration
\*---------------------------------------------------------------------------*/

class trackedDictionary
{
    // Private Data

        const dictionary* dict_;

        //- Keywords asked for (null: none recorded)
        wordHashSet* asked_;


    // Private Member Functions

        void record(const word& key) const
        {
            if (asked_)
            {
                asked_->insert(key);
            }
        }


public:

    // Constructors

        //- A view of dict recording the keywords asked for into asked
        trackedDictionary(const dictionary& dict, wordHashSet& asked)
        :
            dict_(&dict),
            asked_(&asked)
        {}

        //- A view that records nothing (implicit: a part may be built
        //  from a plain dictionary)
        trackedDictionary(const dictionary& dict)
        :
            dict_(&dict),
            asked_(nullptr)
        {}


    // Member Functions

        //- The dictionary (FatalIOError, OpenFOAM's readers: not recorded)
        const dictionary& dict() const { return *dict_; }
        operator const dictionary&() const { return *dict_; }

        const fileName& name() const { return dict_->name(); }

        template<class T>
        T get(const word& key) const
        {
            record(key);
            return dict_->get<T>(key);
        }

        template<class T>
        T getOrDefault(const word& key, const T& deflt) const
        {
            record(key);
            return dict_->getOrDefault<T>(key, deflt);
        }

        template<class T, class Predicate>
        T getCheck(const word& key, const Predicate& pred) const
        {
            record(key);
            return dict_->getCheck<T>(key, pred);
        }

        bool found(const word& key) const
        {
            record(key);
            return dict_->found(key);
        }

        bool isDict(const word& key) const
        {
            record(key);
            return dict_->isDict(key);
        }

        //- The sub-dictionary key, or null (its entries are not recorded)
        const dictionary* findDict(const word& key) const
        {
            record(key);
            return dict_->findDict(key);
        }

        //- The sub-dictionary key (its entries are not recorded)
        const dictionary& subDict(const word& key) const
        {
            record(key);
            return dict_->subDict(key);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
