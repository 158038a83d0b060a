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

#include "dqmomSegregation.H"
#include "fvc.H"
#include "OFstream.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(dqmomSegregation, 0);
    addToRunTimeSelectionTable(functionObject, dqmomSegregation, dictionary);
}
}

const Foam::Enum
<
    Foam::functionObjects::dqmomSegregation::methodType
>
Foam::functionObjects::dqmomSegregation::methodTypeNames
({
    { methodType::dqmom, "dqmom" },
    { methodType::classes, "classes" },
});

const Foam::Enum
<
    Foam::functionObjects::dqmomSegregation::segregationSchemeType
>
Foam::functionObjects::dqmomSegregation::segregationSchemeTypeNames
({
    { segregationSchemeType::upwind, "upwind" },
    { segregationSchemeType::vanLeer, "vanLeer" },
    { segregationSchemeType::Minmod, "Minmod" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::dqmomSegregation::updateDerivedFields()
{
    // Node of a weight that has (nearly) vanished: the inflow node, so that
    // the derived state depends on the transported state only (restart)
    const scalar weightSmall = 1e-12;

    auto nodeValue = [&](label a, scalar w, scalar s)
    {
        return w > weightSmall ? s/w : inflowNodes_[a];
    };

    // Cells and non-coupled patch faces; coupled ones are evaluated after
    const label nCells = mesh_.nCells();

    if (method_ == methodType::dqmom)
    {
        for (label a = 0; a < n_; ++a)
        {
            scalarField& xi = nodes_[a].primitiveFieldRef();
            const scalarField& w = weights_[a];
            const scalarField& s = sigmas_[a];
            for (label celli = 0; celli < nCells; ++celli)
            {
                xi[celli] = nodeValue(a, w[celli], s[celli]);
            }

            forAll(mesh_.boundary(), patchi)
            {
                if (mesh_.boundary()[patchi].coupled()) continue;

                const scalarField& wp = weights_[a].boundaryField()[patchi];
                const scalarField& sp = sigmas_[a].boundaryField()[patchi];
                scalarField xip(wp.size());
                forAll(xip, facei)
                {
                    xip[facei] = nodeValue(a, wp[facei], sp[facei]);
                }
                nodes_[a].boundaryFieldRef()[patchi] == xip;
            }
            nodes_[a].correctBoundaryConditions();
        }
    }

    // Moments M_k = sum_a phi_a xi_a^k (Eq. 17), k = 0..3, by repeated
    // multiplication
    auto addMoments = [](scalar w, scalar xi, scalar m[4])
    {
        scalar p = w;
        for (label k = 0; k < 4; ++k)
        {
            m[k] += p;
            p *= xi;
        }
    };

    {
        scalarField& m0 = moments_[0].primitiveFieldRef();
        scalarField& m1 = moments_[1].primitiveFieldRef();
        scalarField& m2 = moments_[2].primitiveFieldRef();
        scalarField& m3 = moments_[3].primitiveFieldRef();
        for (label celli = 0; celli < nCells; ++celli)
        {
            scalar m[4] = {0, 0, 0, 0};
            for (label a = 0; a < n_; ++a)
            {
                addMoments(weights_[a][celli], nodes_[a][celli], m);
            }
            m0[celli] = m[0];
            m1[celli] = m[1];
            m2[celli] = m[2];
            m3[celli] = m[3];
        }
    }

    forAll(mesh_.boundary(), patchi)
    {
        if (mesh_.boundary()[patchi].coupled()) continue;

        const label nFaces = mesh_.boundary()[patchi].size();
        List<scalarField> mp(4, scalarField(nFaces, Zero));
        for (label a = 0; a < n_; ++a)
        {
            const scalarField& wp = weights_[a].boundaryField()[patchi];
            const scalarField& xip = nodes_[a].boundaryField()[patchi];
            for (label facei = 0; facei < nFaces; ++facei)
            {
                scalar m[4] = {0, 0, 0, 0};
                addMoments(wp[facei], xip[facei], m);
                for (label k = 0; k < 4; ++k)
                {
                    mp[k][facei] += m[k];
                }
            }
        }
        for (label k = 0; k < 4; ++k)
        {
            moments_[k].boundaryFieldRef()[patchi] == mp[k];
        }
    }

    for (label k = 0; k < 4; ++k)
    {
        moments_[k].correctBoundaryConditions();
    }

    // Mean diameter M1/M0 (Eq. 42)
    scalar dInflow = 0;
    scalar wInflow = 0;
    forAll(inflowWeights_, a)
    {
        dInflow += inflowWeights_[a]*inflowNodes_[a];
        wInflow += inflowWeights_[a];
    }
    dInflow /= wInflow;

    const volScalarField& M0 = moments_[0];
    const volScalarField& M1 = moments_[1];
    volScalarField& d = *dMean_;

    auto meanDiameter = [&](scalar m0, scalar m1)
    {
        return m0 > SMALL ? m1/m0 : dInflow;
    };

    scalarField& dc = d.primitiveFieldRef();
    for (label celli = 0; celli < nCells; ++celli)
    {
        dc[celli] = meanDiameter(M0[celli], M1[celli]);
    }
    forAll(mesh_.boundary(), patchi)
    {
        if (mesh_.boundary()[patchi].coupled()) continue;

        const scalarField& m0 = M0.boundaryField()[patchi];
        const scalarField& m1 = M1.boundaryField()[patchi];
        scalarField dp(m0.size());
        forAll(dp, facei)
        {
            dp[facei] = meanDiameter(m0[facei], m1[facei]);
        }
        d.boundaryFieldRef()[patchi] == dp;
    }
    d.correctBoundaryConditions();
}


void Foam::functionObjects::dqmomSegregation::checkFinite
(
    const List<scalarField>& weights0,
    const List<scalarField>& sigmas0
)
{
    label badCell = -1;
    word badField;

    auto scan = [&](const PtrList<volScalarField>& fields)
    {
        for (const volScalarField& f : fields)
        {
            forAll(f, celli)
            {
                if (badCell < 0 && !std::isfinite(f[celli]))
                {
                    badCell = celli;
                    badField = f.name();
                }
            }
        }
    };
    scan(weights_);
    scan(sigmas_);
    scan(nodes_);
    scan(moments_);

    if (!returnReduce(badCell >= 0, orOp<bool>()))
    {
        return;
    }

    // Restore and write the last good state under the previous time
    const Time& runTime = mesh_.time();
    const word lastGood(runTime.timeName(stepStartTime_));

    for (label a = 0; a < n_; ++a)
    {
        weights_[a].primitiveFieldRef() = weights0[a];
        weights_[a].correctBoundaryConditions();
        if (method_ == methodType::dqmom)
        {
            sigmas_[a].primitiveFieldRef() = sigmas0[a];
            sigmas_[a].correctBoundaryConditions();
        }
    }
    updateDerivedFields();

    // Written by hand: regIOobject::write() would use the current time
    const fileName dir(runTime.path()/lastGood);
    mkDir(dir);
    auto writeAt = [&](const volScalarField& f)
    {
        OFstream os(dir/f.name());
        f.writeHeader(os);
        os << f;
        IOobject::writeEndDivider(os);
    };
    for (const volScalarField& f : weights_) writeAt(f);
    for (const volScalarField& f : sigmas_) writeAt(f);
    for (const volScalarField& f : nodes_) writeAt(f);
    for (const volScalarField& f : moments_) writeAt(f);
    writeAt(*dMean_);

    if (badCell >= 0)
    {
        FatalErrorInFunction
            << "Non-finite " << badField << " in cell " << badCell
            << " (centre " << mesh_.C()[badCell] << ", processor "
            << Pstream::myProcNo() << ") at time " << runTime.timeName()
            << "; the last good state (time " << lastGood
            << ") was written" << exit(FatalError);
    }
    FatalErrorInFunction
        << "Non-finite weights on another processor at time "
        << runTime.timeName() << "; the last good state (time " << lastGood
        << ") was written" << exit(FatalError);
}


void Foam::functionObjects::dqmomSegregation::writeFields() const
{
    for (const volScalarField& f : weights_) f.write();
    for (const volScalarField& f : sigmas_) f.write();
    for (const volScalarField& f : nodes_) f.write();
    for (const volScalarField& f : moments_) f.write();
    dMean_->write();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::dqmomSegregation::dqmomSegregation
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(obr_, name),
    alphaName_(),
    UName_(),
    alphaPhiName_(),
    method_(methodType::dqmom),
    n_(0),
    c_(0),
    gravity_(Zero),
    normal_(Zero),
    flowDirection_(Zero),
    segregationAcceleration_(Zero),
    dMin_(0),
    dMax_(0),
    segregationScheme_(segregationSchemeType::upwind),
    segregationCo_(0),
    maxSegregationCo_(0.5),
    alphaMin_(1e-3),
    alphaRegularisation_(1e-10),
    collapseTolerance_(seg::defaultCollapseTolerance),
    transportInterval_(1),
    deferredCorrection_(false),
    shareOperator_(true),
    intervalSteps_(0),
    intervalTime_(0),
    stepDeltaT_(0),
    stepStartTime_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::dqmomSegregation::~dqmomSegregation()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::dqmomSegregation::read(const dictionary& dict)
{
    if (!weights_.empty())
    {
        // The model is fixed at start-up: its state lives in the fields
        Info<< type() << ' ' << name() << ": settings are read at start-up"
            << " only; changes ignored" << endl;
        return true;
    }

    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    Info<< type() << ' ' << name() << ':' << nl;

    alphaName_ = dict.get<word>("alpha");
    if (!mesh_.foundObject<volScalarField>(alphaName_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alpha': no phase-fraction field '" << alphaName_
            << "' in the mesh database" << exit(FatalIOError);
    }
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);

    UName_ = dict.getOrDefault<word>("U", "U");
    if (!mesh_.foundObject<volVectorField>(UName_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'U': no velocity field '" << UName_
            << "' in the mesh database" << exit(FatalIOError);
    }

    alphaPhiName_ = dict.getOrDefault<word>
    (
        "alphaPhi",
        IOobject::groupName("alphaPhi0", alpha.group())
    );
    if (!mesh_.foundObject<surfaceScalarField>(alphaPhiName_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaPhi': no phase flux '" << alphaPhiName_
            << "' in the mesh database (interFoam registers"
            << " alphaPhi0.<phase>)" << exit(FatalIOError);
    }

    const label nAlphaSubCycles =
        mesh_.solverDict(alphaName_).getOrDefault<label>("nAlphaSubCycles", 1);
    if (nAlphaSubCycles != 1)
    {
        FatalIOErrorInFunction(mesh_.solverDict(alphaName_))
            << "Entry 'nAlphaSubCycles' " << nAlphaSubCycles
            << ": " << type() << " needs 1 (the phase flux of the whole"
            << " time step)" << exit(FatalIOError);
    }

    {
        const word methodName(dict.get<word>("method"));
        if (!methodTypeNames.found(methodName))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'method' " << methodName << ": expected one of "
                << methodTypeNames << exit(FatalIOError);
        }
        method_ = methodTypeNames[methodName];
    }

    n_ = dict.getOrDefault<label>("nodes", 2);
    if (method_ == methodType::dqmom && (n_ < 1 || n_ > 5))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nodes' " << n_ << ": expected 1 to 5"
            << exit(FatalIOError);
    }

    c_ = dict.get<scalar>("c");
    if (!(c_ > 0) || !std::isfinite(c_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'c' " << c_ << ": the drag coefficient must be > 0"
            << " [s^-2]" << exit(FatalIOError);
    }

    readDiffusivity(dict);
    readPsd(dict);
    setInflowQuadrature(dict);
    readGravity(dict);

    // The explicit segregation flux: 'Gauss <upwind|vanLeer|Minmod>' as
    // the divSchemes entry div(segregation,dqmom)
    {
        const word schemeName("div(segregation,dqmom)");
        ITstream& is = mesh_.divScheme(schemeName);
        const word gauss(is);
        const word limiterName(is);
        if
        (
            gauss != "Gauss"
         || !segregationSchemeTypeNames.found(limiterName)
        )
        {
            FatalIOErrorInFunction(mesh_.schemesDict())
                << "Entry divSchemes/" << schemeName << ": expected Gauss "
                << segregationSchemeTypeNames << ", found '" << gauss << ' '
                << limiterName << "'" << exit(FatalIOError);
        }
        segregationScheme_ = segregationSchemeTypeNames[limiterName];
    }

    maxSegregationCo_ = dict.getOrDefault<scalar>("maxSegregationCo", 0.5);
    alphaMin_ = dict.getOrDefault<scalar>("alphaMin", 1e-3);
    alphaRegularisation_ =
        dict.getOrDefault<scalar>("alphaRegularisation", 1e-10);
    collapseTolerance_ = dict.getOrDefault<scalar>
    (
        "collapseTolerance",
        seg::defaultCollapseTolerance
    );

    if (!(maxSegregationCo_ > 0 && maxSegregationCo_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxSegregationCo' " << maxSegregationCo_
            << ": expected 0 < maxSegregationCo <= 1" << exit(FatalIOError);
    }
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaMin' " << alphaMin_ << ": expected 0 < alphaMin < 1"
            << exit(FatalIOError);
    }
    if (!(alphaRegularisation_ >= 0 && alphaRegularisation_ < 1e-3))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaRegularisation' " << alphaRegularisation_
            << ": expected 0 <= alphaRegularisation < 1e-3"
            << exit(FatalIOError);
    }
    transportInterval_ = dict.getOrDefault<label>("transportInterval", 1);
    shareOperator_ = dict.getOrDefault<bool>("shareOperator", true);
    {
        // Bulk convection other than 'Gauss upwind': deferred correction
        ITstream& is = mesh_.divScheme("div(" + alphaPhiName_ + ",dqmom)");
        deferredCorrection_ =
            !(
                is.size() == 2
             && is[0].isWord() && is[0].wordToken() == "Gauss"
             && is[1].isWord() && is[1].wordToken() == "upwind"
            );
        is.rewind();
    }
    if (transportInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'transportInterval' " << transportInterval_
            << ": expected a number of time steps >= 1" << exit(FatalIOError);
    }
    if (!(collapseTolerance_ > 0 && collapseTolerance_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'collapseTolerance' " << collapseTolerance_
            << ": expected 0 < collapseTolerance < 1" << exit(FatalIOError);
    }

    Info<< "    method " << methodTypeNames[method_] << ", " << n_
        << (method_ == methodType::dqmom ? " nodes" : " classes")
        << ", c = " << c_ << " s^-2" << nl
        << "    inflow weights " << inflowWeights_ << nl
        << "    inflow nodes [m] " << inflowNodes_ << nl
        << "    PSD range [" << dMin_ << ", " << dMax_ << "] m" << nl
        << "    phase " << alphaName_ << ", flux " << alphaPhiName_
        << ", velocity " << UName_ << nl
        << "    numerics: segregation flux "
        << segregationSchemeTypeNames[segregationScheme_]
        << ", maxSegregationCo " << maxSegregationCo_
        << ", alphaMin " << alphaMin_ << ", alphaRegularisation "
        << alphaRegularisation_ << ", collapseTolerance "
        << collapseTolerance_ << ", transportInterval "
        << transportInterval_ << " time step(s), bulk convection "
        << (deferredCorrection_ ? "upwind + deferred correction" : "upwind")
        << ", shareOperator " << shareOperator_ << nl
        << "    schemes: div(" << alphaPhiName_ << ",dqmom),"
        << " div(segregation,dqmom),"
        << " laplacian(Dalpha,dqmom); solvers for weight*, sigma*" << endl;

    if (method_ == methodType::dqmom && n_ > 2)
    {
        sourceSolver_.reset
        (
            new seg::DqmomSourceSolver(n_, collapseTolerance_)
        );
    }

    if (dict.found("layers"))
    {
        layers_.reset
        (
            new layerStatistics
            (
                mesh_,
                dict.subDict("layers"),
                normal_,
                flowDirection_
            )
        );

        resetFile("layers");
        if (Pstream::master())
        {
            file()
                << "t_s,layer,M0,M1_mm,M2_mm2,M3_mm3,xi1_mm,w1,xi2_mm,w2"
                << endl;
            depthFilePtr_ = createFile("depth");
            depthFilePtr_() << "t_s,depth_mm" << endl;
        }
    }
    else
    {
        Info<< "    no 'layers' dictionary: no layer statistics" << endl;
    }

    createFields();

    Info<< endl;

    return true;
}


bool Foam::functionObjects::dqmomSegregation::write()
{
    if (!layers_)
    {
        return true;
    }

    // The layers of the current time
    advancePending();

    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);

    const scalar H = layers_->depth(alpha);

    UPtrList<const volScalarField> moments(4);
    for (label k = 0; k < 4; ++k)
    {
        moments.set(k, &moments_[k]);
    }

    const FixedList<layerStatistics::layer, 3> result =
        layers_->compute(alpha, moments, H);

    Info<< type() << ' ' << name() << ": bed depth " << 1e3*H << " mm";
    if (H < 3*layers_->thickness())
    {
        Info<< " (< 3 layer thicknesses: the layers overlap)";
    }
    Info<< endl;

    if (Pstream::master())
    {
        const scalar t = mesh_.time().value();
        OFstream& os = file();
        os.precision(writePrecision_);

        forAll(result, layeri)
        {
            const layerStatistics::layer& L = result[layeri];
            os  << t << ',' << layerStatistics::layerNames[layeri]
                << ',' << L.moments[0]
                << ',' << 1e3*L.moments[1]
                << ',' << 1e6*L.moments[2]
                << ',' << 1e9*L.moments[3]
                << ',' << 1e3*L.nodes[0] << ',' << L.weights[0]
                << ',' << 1e3*L.nodes[1] << ',' << L.weights[1]
                << nl;
        }
        os.flush();

        depthFilePtr_().precision(writePrecision_);
        depthFilePtr_() << t << ',' << 1e3*H << endl;
    }

    return true;
}


// ************************************************************************* //
