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
    The start-up checks of dqmomSegregation's dictionary and case that
    refuse what it does not support: executeControl/executeInterval that
    skip flow steps, unknown and misspelt entries, moving meshes. Part of
    the dqmomSegregation class; see dqmomSegregation.H.

\*---------------------------------------------------------------------------*/

#include "dqmomSegregation.H"
#include "cyclicAMIPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "IOdictionary.H"
#include "IFstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::dqmomSegregation::checkStaticMesh() const
{
    // The population balance uses one cell volume for both time levels,
    // no mesh flux, and caches geometry (a_s & S_f, the chute axes): a
    // moving mesh would be wrong without a symptom
    const char* advice =
        ": dqmomSegregation supports static meshes only (one cell volume"
        " for both time levels, no mesh flux, cached geometry). For a"
        " rotating drum keep the mesh static and turn the wall: U patch"
        " type rotatingWallVelocity (origin, axis, omega)";

    IOobject io
    (
        "dynamicMeshDict",
        mesh_.time().constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (returnReduce(io.typeHeaderOk<IOdictionary>(true), orOp<bool>()))
    {
        const IOdictionary dynamicMeshDict(io);
        const word type
        (
            dynamicMeshDict.getOrDefault<word>("dynamicFvMesh", "staticFvMesh")
        );
        if (type != "staticFvMesh")
        {
            FatalIOErrorInFunction(dynamicMeshDict)
                << "Entry 'dynamicFvMesh " << type << "' of "
                << "constant/dynamicMeshDict: a mesh that can move or change"
                << advice << "; remove constant/dynamicMeshDict or set"
                << " 'dynamicFvMesh staticFvMesh'" << exit(FatalIOError);
        }
    }
    if (mesh_.moving() || mesh_.topoChanging())
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": the mesh "
            << (mesh_.moving() ? "moves" : "changes its topology")
            << " at time " << mesh_.time().timeName() << advice
            << exit(FatalError);
    }
}


void Foam::functionObjects::dqmomSegregation::checkCoupledPatches
(
    const dictionary& dict
) const
{
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        const char* why = nullptr;
        if (isA<cyclicAMIPolyPatch>(pp))
        {
            why = "an arbitrarily coupled (AMI) patch: the explicit segregation"
                " exchange across it is only approximately conservative";
        }
        else if
        (
            isA<cyclicPolyPatch>(pp)
         && !refCast<const cyclicPolyPatch>(pp).parallel()
        )
        {
            why = "a cyclic with a rotational transform: the segregation"
                " direction a_s is not rotated across it";
        }
        if (why)
        {
            // (an IOerror: functionObjectList would turn a FatalError of
            // the construction into a warning and run on without it)
            FatalIOErrorInFunction(dict)
                << type() << ' ' << name() << ": patch " << pp.name()
                << " (type " << pp.type() << ") is " << why << ". Supported"
                << " coupled patches: processor and translational (or"
                << " untransformed) cyclic. Use a full-circle mesh or a"
                << " translational cyclic" << exit(FatalIOError);
        }
    }
}


void Foam::functionObjects::dqmomSegregation::checkLayerWriteInterval
(
    const dictionary& dict
) const
{
    const word control = dict.getOrDefault<word>("writeControl", "timeStep");
    if (!layers_ || intervalControl_.everyStep() || control != "timeStep")
    {
        return;
    }
    const label interval = dict.getOrDefault<label>("writeInterval", 1);
    const label N = intervalControl_.maxSteps();
    if (interval < N)
    {
        WarningInFunction
            << type() << ' ' << name() << ": layers with writeControl "
            << control << ", writeInterval " << interval << ": every layer"
            << " row brings the population balance up to date, so it"
            << " advances every " << interval << " flow step(s), not every "
            << N << " (transportInterval "
            << intervalControl_.description().c_str() << "). Set"
            << " writeInterval to a multiple of " << N << " or a time-based"
            << " writeControl (adjustableRunTime) for the layer rows" << endl;
    }
}


void Foam::functionObjects::dqmomSegregation::checkExecuteControl
(
    const dictionary& dict
) const
{
    const word control =
        dict.getOrDefault<word>("executeControl", "timeStep");
    const label interval = dict.getOrDefault<label>("executeInterval", 1);
    if (control != "timeStep" || interval != 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'executeControl " << control << "; executeInterval "
            << interval << "': " << type() << " must execute every time"
            << " step (it integrates the step it is called in, so skipped"
            << " steps would be lost physical time). Remove both entries"
            << " (default: timeStep, 1) and set 'transportInterval N' or"
            << " 'transportInterval auto' for fewer population-balance steps"
            << exit(FatalIOError);
    }
}


void Foam::functionObjects::dqmomSegregation::checkNoSkippedStep()
{
    const label index = mesh_.time().timeIndex();
    if (lastExecutedIndex_ >= 0 && index != lastExecutedIndex_ + 1)
    {
        FatalErrorInFunction
            << type() << ' ' << name() << ": executed at time step " << index
            << " (t = " << mesh_.time().timeName() << " s) after step "
            << lastExecutedIndex_ << ": " << (index - lastExecutedIndex_ - 1)
            << " flow step(s) did not reach the population balance, whose"
            << " state would lag the flow. Something switched the function"
            << " object off between them (a run-time edit of 'enabled',"
            << " 'executeControl' or a trigger); keep it executing every"
            << " step and use 'transportInterval' for fewer steps"
            << exit(FatalError);
    }
    lastExecutedIndex_ = index;
}


Foam::wordHashSet
Foam::functionObjects::dqmomSegregation::writtenEntries() const
{
    // The parsed dictionary keeps no trace of #include (its entries are
    // renamed with its scope when functionObjectList copies it): scan the
    // tokens of system/controlDict and of the files it #includes for
    // '<name> {' and take the keywords that begin a statement at the top
    // level of that block. Directives (#include "file", #remove ...) and
    // their argument are no keywords.
    const fileName controlDictFile(mesh_.time().controlDict().name());
    DynamicList<fileName> files(1, controlDictFile);
    wordHashSet written;

    for (label filei = 0; filei < files.size(); ++filei)
    {
        IFstream is(files[filei]);
        if (!is.good())
        {
            continue;
        }
        label depth = 0;        // braces open
        label blockDepth = -1;  // depth of this function object's block
        bool statementStart = true;
        bool skipArgument = false;
        token prev, t;
        while (is.read(t).good() && t.good())
        {
            if (t.isPunctuation())
            {
                const token::punctuationToken p = t.pToken();
                if (p == token::BEGIN_BLOCK)
                {
                    if
                    (
                        blockDepth < 0 && prev.isWord()
                     && prev.wordToken() == name()
                    )
                    {
                        blockDepth = depth + 1;
                    }
                    ++depth;
                }
                else if (p == token::END_BLOCK)
                {
                    if (depth == blockDepth)
                    {
                        return written;
                    }
                    --depth;
                }
                statementStart =
                    (p == token::END_STATEMENT || p == token::BEGIN_BLOCK
                  || p == token::END_BLOCK);
                prev = t;
                continue;
            }

            const bool directive =
                t.isWord() && t.wordToken().size() && t.wordToken()[0] == '#';
            if (skipArgument)
            {
                // The argument of a directive: an #included file is
                // scanned too (it may hold this block)
                skipArgument = false;
                if
                (
                    t.isString() && prev.isWord()
                 && prev.wordToken().substr(0, 8) == "#include"
                 && blockDepth < 0
                )
                {
                    fileName file(t.stringToken());
                    file.expand();
                    files.append
                    (
                        file.isAbsolute() ? file : files[filei].path()/file
                    );
                }
                statementStart = true;
            }
            else if (directive)
            {
                skipArgument = true;
            }
            else if
            (
                statementStart && t.isWord() && blockDepth > 0
             && depth == blockDepth
            )
            {
                written.insert(t.wordToken());
                statementStart = false;
            }
            else
            {
                statementStart = false;
            }
            prev = t;
        }
    }
    // (not found)
    return wordHashSet();
}


void Foam::functionObjects::dqmomSegregation::checkKnownEntries
(
    const dictionary& dict,
    const wordHashSet& asked,
    const bool complete
) const
{
    // Known: what read(), the closures and the parts asked for, and the
    // entries OpenFOAM reads for every function object (functionObject,
    // functionObjectList, timeControl, regionFunctionObject, writeFile)
    static const wordHashSet functionObjectEntries
    ({
        "type", "libs", "enabled", "log", "region", "timeStart", "timeEnd",
        "executeControl", "executeInterval", "writeControl", "writeInterval",
        "writePrecision", "writeToFile", "useUserTime", "updateHeader"
    });
    wordHashSet known(asked);
    known |= functionObjectEntries;

    // A key within two edits of a known one, written in the function
    // object's own dictionary (writtenEntries), is a misspelling (e.g.
    // 'nodse' for 'nodes'): an error, since its default would be used
    // silently. The same key from another file is a warning with the
    // suggestion: cases #include macro parameters (e.g. cases/chute's
    // chuteParameters) into the dictionary for $-expansion, and such a
    // parameter (cAlpha, alphaIn, normalU) is no misspelling. Other
    // unknown keys are warned about only.
    auto editDistance = [](const word& x, const word& y)
    {
        labelList prev(y.size() + 1), cur(y.size() + 1);
        forAll(prev, j) prev[j] = j;
        for (label i = 1; i <= label(x.size()); ++i)
        {
            cur[0] = i;
            for (label j = 1; j <= label(y.size()); ++j)
            {
                const label sub = prev[j - 1] + (x[i - 1] == y[j - 1] ? 0 : 1);
                cur[j] = min(sub, min(prev[j], cur[j - 1]) + 1);
            }
            prev = cur;
        }
        return prev[y.size()];
    };

    // The keywords written in the function object's own dictionary (not
    // read from an #included file): empty if its text is not found
    const wordHashSet written(writtenEntries());

    const wordList valid(known.sortedToc());
    wordList misspelt, unknown, parameters;
    wordList suggestions, parameterSuggestions;
    for (const word& key : dict.sortedToc())
    {
        if (known.found(key))
        {
            continue;
        }
        word nearest;
        if (key.size() >= 4)
        {
            for (const word& k : valid)
            {
                // Incomplete: only an entry asked for and not given (the
                // failure may be its misspelling); the others may be
                // entries of the parts not read yet
                if (!complete && (dict.found(k) || !asked.found(k)))
                {
                    continue;
                }
                if (k.size() >= 4 && editDistance(key, k) <= 2)
                {
                    nearest = k;
                    break;
                }
            }
        }
        if (nearest.empty())
        {
            unknown.append(key);
        }
        else if (written.size() && !written.found(key))
        {
            // From another file than the function object's own entries:
            // an #included parameter file (cAlpha, alphaIn, normalU as
            // $macros), which cannot be a misspelling written here
            parameters.append(key);
            parameterSuggestions.append(nearest);
        }
        else
        {
            misspelt.append(key);
            suggestions.append(nearest);
        }
    }

    if (!misspelt.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown entr" << (misspelt.size() == 1 ? "y " : "ies ")
            << misspelt << " (misspelt? did you mean " << suggestions
            << "; an unknown entry would be ignored and its default used);"
            << " valid entries: " << valid
            << exit(FatalIOError);
    }
    if (!complete)
    {
        // The parts after the failing one have not asked for their
        // entries: the rest is not known to be unused
        return;
    }
    if (!parameters.empty())
    {
        IOWarningInFunction(dict)
            << "entries " << parameters << " of an #included file (macro"
            << " parameters?) are not used by dqmomSegregation; if one is"
            << " meant for it: did you mean " << parameterSuggestions << "?"
            << endl;
    }
    if (!unknown.empty())
    {
        IOWarningInFunction(dict)
            << "entries not used by dqmomSegregation with these settings"
            << " (ignored): " << unknown << endl;
    }
}



// ************************************************************************* //
