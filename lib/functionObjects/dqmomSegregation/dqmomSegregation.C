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
#include "chuteAxes.H"
#include "granularFaces.H"
#include "segregationFluxScheme.H"
#include "dqmomSourceTerms.H"
#include "phaseWeightedTransport.H"
#include "layerStatistics.H"
#include "mallocTuning.H"
#include "fvc.H"
#include "OFstream.H"
#include "profiling.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(dqmomSegregation, 0);
    addToRunTimeSelectionTable(functionObject, dqmomSegregation, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::dqmomSegregation::advance
(
    const volScalarField& alphaOld,
    const surfaceScalarField& alphaPhi,
    const scalar deltaT
)
{
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    const volScalarField::Internal& alpha0 = alphaOld();
    stepStartTime_ = mesh_.time().value() - deltaT;

    sizeDistributionFields& fields = *fields_;
    const label n = fields.size();
    const label nCells = mesh_.nCells();
    const bool withSigma = fields.withSigma();
    const bool segregating = (n > 1);
    const bool diffusing = !diffusivity_->isZero();
    const bool sources = withSigma && segregating && diffusing;

    // Sections of OpenFOAM's profiling (controlDict profiling): where
    // the function object's time goes
    addProfiling(prepare, "dqmomSegregation::prepare");

    // Start-of-step state, for the non-finite check
    const sizeDistributionFields::state start(fields.store());

    // (auto) the dMean mu(I) saw: its change is the lag of the next step
    const scalarField dMeanStart
    (
        intervalControl_.adaptive()
      ? fields.dMean().primitiveField() : scalarField()
    );

    // The shear rate drives the segregation and a diffusivity field
    const bool diffusivityField = diffusing && !diffusivity_->uniform();
    const volScalarField* gammaDotPtr =
        (segregating || diffusivityField)
      ? &gammaDot_.update(mesh_.lookupObject<volVectorField>(UName_))
      : nullptr;

    tmp<volScalarField> tD;
    if (diffusivityField)
    {
        tD = diffusivity_->field(*gammaDotPtr, fields.dMean());
    }
    const volScalarField* DPtr = tD.valid() ? &tD() : nullptr;

    // Face phase fraction and node gradients of the start-of-step state,
    // shared by the sources and the first segregation sub-cycle
    tmp<surfaceScalarField> talphaFace0;
    if (segregating || sources || transport_->deferredCorrection())
    {
        talphaFace0 = granular_->facePhaseFraction(alphaOld);
    }

    PtrList<volVectorField> nodeGradients;
    if (sources || (segregating && segregationFlux_->limited() && withSigma))
    {
        granular_->gradients(fields.nodes(), talphaFace0(), nodeGradients);
    }

    endProfiling(prepare);

    // DQMOM sources from the start-of-step state (Eq. 18)
    addProfiling(sourcesSection, "dqmomSegregation::sources");
    List<scalarField> cPhi(n, scalarField(nCells, Zero));
    List<scalarField> cSigma(withSigma ? n : 0, scalarField(nCells, Zero));
    if (sources)
    {
        sources_->compute
        (
            alphaOld, DPtr, diffusivity_->value(), fields.weights(),
            fields.nodes(), nodeGradients, cPhi, cSigma
        );
    }
    endProfiling(sourcesSection);

    // Explicit segregation at the old phase fraction
    addProfiling(segregation, "dqmomSegregation::segregation");
    label nSub = 0;
    if (segregating)
    {
        const tmp<surfaceScalarField> tkappa
        (
            segregationFlux_->faceCoefficient
            (
                talphaFace0(),
                *gammaDotPtr,
                drag_->faceValues(*gammaDotPtr, fields.dMean())(),
                axes_->segregationAreaFlux()
            )
        );
        nSub = segregationFlux_->segregate
        (
            alpha0, talphaFace0(), tkappa(), deltaT, velocity_(), fields,
            nodeGradients
        );
    }
    endProfiling(segregation);

    // Implicit bulk transport with the solver's phase flux, and diffusion
    addProfiling(transportSection, "dqmomSegregation::transport");
    UPtrList<volScalarField> transported(withSigma ? 2*n : n);
    List<const scalarField*> transportedSources(transported.size());
    for (label a = 0; a < n; ++a)
    {
        const label i = withSigma ? 2*a : a;
        transported.set(i, &fields.weights()[a]);
        transportedSources[i] = &cPhi[a];
        if (withSigma)
        {
            transported.set(i + 1, &fields.sigmas()[a]);
            transportedSources[i + 1] = &cSigma[a];
        }
    }
    transport_->solve
    (
        transported, transportedSources, alpha0, alpha, alphaPhi,
        talphaFace0.valid() ? &talphaFace0() : nullptr,
        diffusing, DPtr, diffusivity_->value(), deltaT
    );
    endProfiling(transportSection);

    addProfiling(finish, "dqmomSegregation::finish");

    scalar granularCorrection = 0;
    scalar emptyCellCorrection = 0;
    fields.normalise
    (
        alpha.primitiveField(), granular_->alphaMin(),
        granularCorrection, emptyCellCorrection
    );
    {
        addProfiling(derived, "dqmomSegregation::finish::derivedFields");
        fields.updateDerived();
    }
    fields.checkFinite(start, stepStartTime_);

    if (intervalControl_.adaptive())
    {
        intervalControl_.update
        (
            mesh_, alpha, granular_->alphaMin(), DPtr,
            diffusing ? diffusivity_->value() : 0, dMeanStart,
            fields.dMean().primitiveField(),
            segregating ? segregationFlux_->courantNumber() : 0, deltaT
        );
    }

    const sizeDistributionFields::bounds b(fields.check());
    Info<< type() << ' ' << name() << ": segregation Co "
        << segregationFlux_->courantNumber() << ", sub-cycles " << nSub
        << ", max|sum w - 1| " << b.sumError << ", w in [" << b.wMin
        << ", " << b.wMax << "], nodes outside the PSD range "
        << b.nodesOutside << ", renormalised granular cells by "
        << granularCorrection << ", near-empty cells by "
        << emptyCellCorrection << endl;
}


void Foam::functionObjects::dqmomSegregation::advancePending()
{
    if (interval_.steps() == 0)
    {
        return;
    }

    Info<< type() << ' ' << name() << ": population-balance step of "
        << interval_.steps() << " time step(s), " << interval_.time() << " s"
        << endl;

    advance(interval_.alphaStart(), interval_.meanPhaseFlux(), interval_.time());
    interval_.clear();

    if (intervalControl_.adaptive())
    {
        Info<< type() << ' ' << name() << ": transportInterval auto: "
            << intervalControl_.report().c_str() << endl;
    }
}


void Foam::functionObjects::dqmomSegregation::createLayerFiles()
{
    resetFile("layers");
    if (Pstream::master())
    {
        // writeFile pads the first item to its column width: no leading
        // spaces in a CSV header (Python's csv would read '    t_s')
        file().width(0);
        file() << layerStatistics::csvHeader << endl;
        depthFilePtr_ = createFile("depth");
        depthFilePtr_().width(0);
        depthFilePtr_() << "t_s,depth_mm" << endl;
    }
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
    stepStartTime_(0),
    pRefTolerance_(0.05)
{
    read(dict);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::functionObjects::dqmomSegregation::~dqmomSegregation()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::dqmomSegregation::read(const dictionary& dict)
{
    if (fields_)
    {
        // The model is fixed at start-up: its state lives in the fields
        Info<< type() << ' ' << name() << ": settings are read at start-up"
            << " only; changes ignored" << endl;
        return true;
    }

    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    Info<< type() << ' ' << name() << ':' << nl;

    checkKnownEntries(dict);

    // The heap policy before the time loop's allocations
    mallocTuning::apply(dict);

    // The solver's fields
    auto requireField = [&](const word& entry, const word& fieldName,
                            bool found, const char* what)
    {
        if (!found)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << entry << "': no " << what << " '"
                << fieldName << "' in the mesh database" << exit(FatalIOError);
        }
    };
    alphaName_ = dict.get<word>("alpha");
    requireField
    (
        "alpha", alphaName_,
        mesh_.foundObject<volScalarField>(alphaName_), "phase-fraction field"
    );
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    UName_ = dict.getOrDefault<word>("U", "U");
    requireField
    (
        "U", UName_, mesh_.foundObject<volVectorField>(UName_),
        "velocity field"
    );
    alphaPhiName_ = dict.getOrDefault<word>
    (
        "alphaPhi",
        IOobject::groupName("alphaPhi0", alpha.group())
    );
    requireField
    (
        "alphaPhi", alphaPhiName_,
        mesh_.foundObject<surfaceScalarField>(alphaPhiName_),
        "phase flux (interFoam registers alphaPhi0.<phase>)"
    );

    const label nAlphaSubCycles =
        mesh_.solverDict(alphaName_).getOrDefault<label>("nAlphaSubCycles", 1);
    if (nAlphaSubCycles != 1)
    {
        FatalIOErrorInFunction(mesh_.solverDict(alphaName_))
            << "Entry 'nAlphaSubCycles' " << nAlphaSubCycles
            << ": " << type() << " needs 1 (the phase flux of the whole"
            << " time step)" << exit(FatalIOError);
    }

    // The population balance
    typedef sizeDistributionFields::methodType methodType;
    const word methodName(dict.get<word>("method"));
    if (!sizeDistributionFields::methodTypeNames.found(methodName))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'method' " << methodName << ": expected one of "
            << sizeDistributionFields::methodTypeNames << exit(FatalIOError);
    }
    const methodType method = sizeDistributionFields::methodTypeNames[methodName];
    const bool dqmom = (method == methodType::dqmom);

    const label nodes = dict.getOrDefault<label>("nodes", 2);
    if (dqmom && (nodes < 1 || nodes > 5))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nodes' " << nodes << ": expected 1 to 5"
            << exit(FatalIOError);
    }

    intervalControl_.read(dict);
    intervalControl_.readState(propertyDict());

    // Closures, each reading its own entries
    velocity_ = segregationVelocity::New(dict);
    drag_ = dragCoefficient::New(dict, mesh_);
    diffusivity_ = diffusivityModel::New(dict);

    readAmbientPressure(dict, alpha.group());

    inflow_.reset(new inflowDistribution(dict, dqmom ? nodes : 0));
    axes_.reset(new chuteAxes(mesh_, dict));

    checkSchemesAndSolvers(dict, dqmom);

    // Numerics, each reading its own controls
    granular_.reset(new granularFaces(mesh_, dict));
    segregationFlux_.reset(new segregationFluxScheme(mesh_, dict, *granular_));
    sources_.reset
    (
        new dqmomSourceTerms
        (
            dict, dqmom ? inflow_->size() : 0, granular_->alphaMin()
        )
    );
    transport_.reset
    (
        new phaseWeightedTransport(mesh_, dict, alphaPhiName_, *granular_)
    );

    Info<< "    method " << methodName << ", " << inflow_->size()
        << (dqmom ? " nodes" : " classes") << nl
        << "    inflow weights " << inflow_->weights() << nl
        << "    inflow nodes [m] " << inflow_->nodes() << nl
        << "    PSD range [" << inflow_->dMin() << ", " << inflow_->dMax()
        << "] m" << nl
        << "    phase " << alphaName_ << ", flux " << alphaPhiName_
        << ", velocity " << UName_ << nl
        << "    numerics: segregation flux " << segregationFlux_->limiterName()
        << ", maxSegregationCo " << segregationFlux_->maxCo()
        << ", alphaMin " << granular_->alphaMin() << ", alphaRegularisation "
        << transport_->alphaRegularisation() << ", collapseTolerance "
        << sources_->collapseTolerance() << ", transportInterval "
        << intervalControl_.description().c_str() << ", bulk convection "
        << (transport_->deferredCorrection() ? "upwind + deferred correction" : "upwind")
        << ", shareOperator " << transport_->shareOperator() << nl
        << "    schemes: " << transport_->bulkSchemeName() << ","
        << " div(segregation,dqmom),"
        << " laplacian(Dalpha,dqmom); solvers for weight*, sigma*" << endl;

    if (dict.found("layers"))
    {
        layers_.reset
        (
            new layerStatistics
            (
                mesh_, dict.subDict("layers"), axes_->normal(),
                axes_->flowDirection()
            )
        );
        createLayerFiles();
    }
    else
    {
        Info<< "    no 'layers' dictionary: no layer statistics" << endl;
    }

    fields_.reset
    (
        new sizeDistributionFields
        (
            mesh_, alpha, method, *inflow_, dict
        )
    );

    Info<< endl;

    return true;
}


bool Foam::functionObjects::dqmomSegregation::execute()
{
    const Time& runTime = mesh_.time();
    const volScalarField& alpha =
        mesh_.lookupObject<volScalarField>(alphaName_);
    const surfaceScalarField& alphaPhi =
        mesh_.lookupObject<surfaceScalarField>(alphaPhiName_);
    const scalar deltaT = runTime.deltaTValue();

    // pRef against the air's pressure at write times (not at the first
    // step: the start from rest has pressure transients of kPa in the bed)
    if (runTime.writeTime())
    {
        checkAmbientPressure();
    }

    if (intervalControl_.everyStep())
    {
        advance(alpha.oldTime(), alphaPhi, deltaT);
    }
    else
    {
        interval_.add(alpha.oldTime(), alphaPhi, runTime.deltaT());

        // Written fields and the end state are those of the current time
        if
        (
            intervalControl_.due(interval_, deltaT)
         || runTime.writeTime()
         || runTime.value() >= runTime.endTime().value() - 0.5*deltaT
        )
        {
            advancePending();
        }
    }

    if (runTime.writeTime())
    {
        fields_->write();
        intervalControl_.writeState(propertyDict());
    }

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
        moments.set(k, &fields_->moments()[k]);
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

        layerStatistics::writeRows(os, t, result);
        os.flush();

        depthFilePtr_().precision(writePrecision_);
        depthFilePtr_() << t << ',' << 1e3*H << endl;
    }

    return true;
}


// ************************************************************************* //
