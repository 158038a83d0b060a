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

#include "mallocTuning.H"
#include "IOstreams.H"

#include <cstdlib>
#include <malloc.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

bool Foam::mallocTuning::applied_ = false;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mallocTuning::apply(const trackedDictionary& dict)
{
    if (!dict.getOrDefault<bool>("mallocTuning", true) || applied_)
    {
        return;
    }
    applied_ = true;

    for
    (
        const char* name
      : {"MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_", "MALLOC_MMAP_THRESHOLD_"}
    )
    {
        if (std::getenv(name))
        {
            Info<< "    mallocTuning: " << name << " set in the environment;"
                << " glibc's tunables kept" << endl;
            return;
        }
    }

    const int trimThreshold = 1 << 30;
    const int topPad = 64 << 20;
    const int mmapThreshold = 32 << 20;     // glibc's maximum on 64-bit
    const bool ok =
        mallopt(M_TRIM_THRESHOLD, trimThreshold) == 1
     && mallopt(M_TOP_PAD, topPad) == 1
     && mallopt(M_MMAP_THRESHOLD, mmapThreshold) == 1;

    Info<< "    mallocTuning: M_TRIM_THRESHOLD " << trimThreshold
        << ", M_TOP_PAD " << topPad << ", M_MMAP_THRESHOLD " << mmapThreshold
        << (ok ? "" : " (not all accepted by this glibc)") << endl;
}


// ************************************************************************* //
