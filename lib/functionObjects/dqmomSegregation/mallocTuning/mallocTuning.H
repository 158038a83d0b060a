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
    Foam::mallocTuning

Group
    grpSolversFunctionObjects

Description
    Keeps glibc from returning the heap top to the kernel after every time
    step. interFoam allocates and frees fields of about 1 MB per 15 000
    cells each step; with glibc's default trim threshold the freed top is
    returned and page-faulted back at the next allocation, and any extra
    allocation pattern (a function object, a loaded library) makes it
    worse: on the 15 000-cell periodic chute this costs 14-25 % of
    interFoam's step (docs: platform notes, "Heap trimming"). mallopt(3)
    with M_TRIM_THRESHOLD 1 GiB, M_TOP_PAD 64 MiB and M_MMAP_THRESHOLD at
    glibc's maximum (32 MiB on 64-bit) before the time loop's allocations
    removes it, for a few MB more peak memory. Results are unchanged (the
    allocator's policy only).

    Applied once per process by the first dqmomSegregation constructed
    (before the first time step), unless switched off or the user set any
    MALLOC_TRIM_THRESHOLD_, MALLOC_TOP_PAD_ or MALLOC_MMAP_THRESHOLD_
    environment variable (then glibc's own tunables rule).

Usage
    \table
        Property     | Description                         | Type | Req'd | Dflt
        mallocTuning | set the heap policy above           | bool | no    | true
    \endtable

SourceFiles
    mallocTuning.C

\*---------------------------------------------------------------------------*/

#ifndef mallocTuning_H
#define mallocTuning_H

#include "trackedDictionary.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class mallocTuning Declaration
\*---------------------------------------------------------------------------*/

class mallocTuning
{
    //- Applied in this process already
    static bool applied_;

public:

    //- Apply the policy if dict's mallocTuning (default true) asks for it
    //  and it has not been applied; says what it did
    static void apply(const trackedDictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
