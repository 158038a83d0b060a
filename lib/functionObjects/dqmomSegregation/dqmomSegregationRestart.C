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

Description
    The restart state of dqmomSegregation and the check that a restart
    time folder is complete. Part of the dqmomSegregation class; see
    dqmomSegregation.H.

    The order of a write in OpenFOAM v1912 (Time::run, functionObjectList::
    execute): the solver's runTime.write() writes uniform/time and the flow
    fields; at the next runTime.run() every function object executes (this
    one writes its fields), and then functionObjectList writes
    uniform/functionObjects/functionObjectProperties. That file is the last
    of the time folder, and this function object's entry 'restartStateTime'
    is the last of its dictionary there. A restart from a time folder whose
    functionObjectProperties does not hold 'restartStateTime' equal to the
    folder's time (missing file, truncated file, a copy of another time)
    started from a write that did not complete: the flow's fields (phi,
    say, which interFoam silently recomputes from U when it is missing),
    this function object's fields or its transportInterval state may be
    partial.

\*---------------------------------------------------------------------------*/

#include "dqmomSegregation.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace
{
    //- The last entry of this function object's restart state: the write
    //  time it belongs to
    const char* const restartTimeKey = "restartStateTime";
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::dqmomSegregation::writeRestartState()
{
    dictionary& state = propertyDict();
    intervalControl_.writeState(state);

    // Removed and added: an entry set again keeps its place, and this one
    // must come after every other entry of the state
    state.remove(restartTimeKey);
    state.add(restartTimeKey, mesh_.time().value());
}


void Foam::functionObjects::dqmomSegregation::checkRestartState
(
    const trackedDictionary& dict
)
{
    const Time& runTime = mesh_.time();
    if (sizeDistributionFields::firstStart(runTime))
    {
        return;
    }
    const scalar halfStep = 0.5*runTime.deltaTValue();

    scalar stateTime = -GREAT;
    const bool found = propertyDict().readIfPresent(restartTimeKey, stateTime);
    const bool complete = found && mag(stateTime - runTime.value()) <= halfStep;

    // The same decision on every processor (each reads its own file)
    if (returnReduce(complete, andOp<bool>()))
    {
        return;
    }

    const fileName stateFile
    (
        fileName("uniform")/"functionObjects"/"functionObjectProperties"
    );
    const fileName here(runTime.timeName()/stateFile);

    string what;
    if (!isFile(runTime.path()/here))
    {
        what = "is missing";
    }
    else if (found)
    {
        what = "holds the state of time " + Foam::name(stateTime)
          + " (copied from another time?)";
    }
    else
    {
        what = "lacks the state of '" + name() + "' (truncated, or the"
            " function object was renamed or added since?)";
    }

    // The latest earlier time folder with a state file, to restart from
    word earlier("none");
    for (const instant& t : runTime.times())
    {
        if
        (
            t.value() < runTime.value() - halfStep
         && isFile(runTime.path()/t.name()/stateFile)
        )
        {
            earlier = t.name();
        }
    }

    if (dict.getOrDefault<bool>("initialiseMissing", false))
    {
        WarningInFunction
            << "Restart from time folder '" << runTime.timeName() << "': "
            << here.c_str() << ' ' << what.c_str() << "; starting anyway"
            << " (initialiseMissing true): transportInterval auto starts its"
            << " schedule afresh and the run may not reproduce an"
            << " uninterrupted one" << endl;
        return;
    }

    // An IOerror: functionObjectList turns a FatalError of a function
    // object's construction into a warning and runs on without it
    FatalIOErrorInFunction(dict)
        << "Restart from time folder '" << runTime.timeName() << "': "
        << here.c_str() << ' ' << what.c_str() << ": the write of time "
        << runTime.timeName() << " did not complete (a run killed while"
        << " writing?), so its flow fields, population-balance fields or"
        << " restart state may be partial. Restart from an earlier complete"
        << " time (latest with a state file: " << earlier << "), or set"
        << " 'initialiseMissing true;' to start anyway" << exit(FatalIOError);
}


// ************************************************************************* //
