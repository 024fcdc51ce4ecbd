/*---------------------------------------------------------------------------*\
  dsmcParcelFoam: gas-solid flows with particle clusters (OpenFOAM v1912)
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the dsmcParcelFoam developers.  Built on OpenFOAM
    (Copyright (C) 2011-2019 OpenFOAM Foundation, 2015-2019 OpenCFD Ltd.);
    where a file follows OpenFOAM's code, its Description says which.

    This file is part of dsmcParcelFoam.  dsmcParcelFoam is free software:
    you can redistribute it and/or modify it under the terms of the GNU
    General Public License as published by the Free Software Foundation,
    either version 3 of the License, or (at your option) any later version.
    It is distributed WITHOUT ANY WARRANTY; see the GNU General Public
    License in the LICENSE file.
\*---------------------------------------------------------------------------*/

#include "diffusionCouplingFilter.H"
#include "addToRunTimeSelectionTable.H"
#include "laplacianScheme.H"
#include "fvmSup.H"
#include "surfaceFields.H"
#include "zeroGradientFvPatchFields.H"
#include "IStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingFilters
{
    defineTypeNameAndDebug(diffusion, 0);
    addToRunTimeSelectionTable(couplingFilter, diffusion, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::couplingFilters::diffusion::readWidth() const
{
    const scalar width = dict_.get<scalar>("width");

    if (!(width > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword width of couplingFilter (type diffusion) must be"
            << " positive, not " << width << ": it is the filter kernel's"
            << " standard deviation [m]" << exit(FatalIOError);
    }

    // The box's extents along the solution directions (the mesh bounds
    // are global); not the thickness of a 2D mesh's empty direction
    const Vector<label>& solutionD = mesh_.solutionD();
    const vector span = mesh_.bounds().span();
    scalar smallestSpan = GREAT;
    scalar emptyThickness = 1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] > 0)
        {
            smallestSpan = min(smallestSpan, span[d]);
        }
        else
        {
            emptyThickness *= span[d];
        }
    }

    if (width > 0.5*smallestSpan)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword width of couplingFilter (type diffusion) is "
            << width << " m, larger than half the box (" << 0.5*smallestSpan
            << " m, half its smallest extent " << smallestSpan
            << " m along a solution direction): the kernel would wrap"
            << " around the periodic box onto itself" << exit(FatalIOError);
    }

    // Mean cell size in the solution directions
    const scalar meanVolume =
        gSum(mesh_.V())/returnReduce(mesh_.nCells(), sumOp<label>());
    const scalar cellSize =
        Foam::pow(meanVolume/emptyThickness, 1.0/mesh_.nSolutionD());

    if (width < cellSize)
    {
        WarningInFunction
            << "couplingFilter width " << width << " m is below the mean"
            << " cell size " << cellSize << " m (" << width/cellSize
            << " cells): the filter then filters almost nothing" << endl;
    }

    return width;
}


Foam::label Foam::couplingFilters::diffusion::readSteps() const
{
    const label nSteps = dict_.getOrDefault<label>("nSteps", 2);

    if (nSteps < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "Keyword nSteps of couplingFilter (type diffusion) must be at"
            << " least 1, not " << nSteps << exit(FatalIOError);
    }

    return nSteps;
}


void Foam::couplingFilters::diffusion::filterInPlace(scalarField& field)
{
    const scalar start = clock_.elapsedTime();
    const scalarField& V = mesh_.V();
    const lduMatrix& A = solveMatrix_();
    const FieldField<Field, scalar>& boundaryCoeffs =
        matrix_().boundaryCoeffs();

    solveScalarField psi(field.size());
    solveScalarField source(field.size());
    solveScalarField Apsi(field.size());

    for (label step = 0; step < nSteps_; ++step)
    {
        // The unfiltered field is the first guess: a uniform part needs
        // no iteration
        psi = field;
        source = V*field;

        // Patches that are not coupled add their sources (none for the
        // zero-gradient work field; the periodic box has no such patch)
        forAll(interfaces_, patchi)
        {
            if (!interfaces_.set(patchi))
            {
                const labelUList& faceCells =
                    mesh_.lduAddr().patchAddr(patchi);
                const scalarField& coeffs = boundaryCoeffs[patchi];
                forAll(faceCells, facei)
                {
                    source[faceCells[facei]] += coeffs[facei];
                }
            }
        }

        const solverPerformance performance(solver_->solve(psi, source));

        // The conservative update phi + kappa L psi = phi + psi - A psi/V:
        // the solution plus the solve's residual over V, whose domain
        // integral is phi's to round-off (the face coefficients of L
        // cancel pairwise in the domain sum)
        A.Amul(Apsi, psi, boundaryCoeffs, interfaces_, 0);
        forAll(field, celli)
        {
            field[celli] += psi[celli] - Apsi[celli]/V[celli];
        }

        ++nSolves_;
        maxIterations_ = max(maxIterations_, performance.nIterations());
        maxFinalResidual_ =
            max(maxFinalResidual_, performance.finalResidual());
        if (!performance.converged())
        {
            ++nNotConverged_;
        }
    }

    const scalar elapsed = clock_.elapsedTime() - start;
    stepTime_ += elapsed;
    wallTime_ += elapsed;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingFilters::diffusion::diffusion
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    couplingFilter(mesh, dict),
    width_(readWidth()),
    nSteps_(readSteps()),
    solverControls_(),
    work_
    (
        IOobject
        (
            "couplingFilter",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    matrix_(nullptr),
    solveMatrix_(nullptr),
    interfaces_(work_.boundaryField().scalarInterfaces()),
    solver_(nullptr)
{
    solverControls_.add("solver", word("PCG"));
    solverControls_.add("preconditioner", word("DIC"));
    solverControls_.add("tolerance", 1e-6);
    solverControls_.add("relTol", 0.0);
    solverControls_.merge(dict.subOrEmptyDict("solver"));

    // Each step's coefficient kappa = width^2/(2 nSteps) gives the
    // variance width^2 along each direction over the nSteps
    const surfaceScalarField kappaf
    (
        IOobject
        (
            "couplingFilterKappa",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar("kappa", dimArea, sqr(width_)/(2*nSteps_))
    );

    // The case's own laplacianSchemes do not change the filter
    IStringStream schemeData("Gauss linear uncorrected");
    tmp<fv::laplacianScheme<scalar, scalar>> laplacian
    (
        fv::laplacianScheme<scalar, scalar>::New(mesh, schemeData)
    );

    matrix_.reset
    (
        new fvScalarMatrix
        (
            fvm::Sp(dimensionedScalar("one", dimless, 1.0), work_)
          - laplacian.ref().fvmLaplacian(kappaf, work_)
        )
    );

    // The matrix as the solver takes it: the coupled patches' implicit
    // part on the diagonal (fvMatrix::addBoundaryDiag), their neighbour
    // part through the interfaces
    const fvScalarMatrix& M = matrix_();
    solveMatrix_.reset(new lduMatrix(M));
    scalarField& diag = solveMatrix_->diag();
    forAll(M.internalCoeffs(), patchi)
    {
        const labelUList& faceCells = mesh.lduAddr().patchAddr(patchi);
        const scalarField& coeffs = M.internalCoeffs()[patchi];
        forAll(faceCells, facei)
        {
            diag[faceCells[facei]] += coeffs[facei];
        }
    }
    solver_ = lduMatrix::solver::New
    (
        work_.name(),
        solveMatrix_(),
        M.boundaryCoeffs(),
        M.internalCoeffs(),
        interfaces_,
        solverControls_
    );

    Info<< "Coupling filter: implicit diffusion, kernel standard deviation "
        << width_ << " m along each of " << mesh.nSolutionD()
        << " directions, " << nSteps_ << " steps of kappa "
        << sqr(width_)/(2*nSteps_) << " m2, solver "
        << solverControls_.get<word>("solver") << " to tolerance "
        << solverControls_.get<scalar>("tolerance") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingFilters::diffusion::report()
{
    if (nSolves_)
    {
        Info<< "Coupling filter: " << nSolves_ << " diffusion solves in "
            << stepTime_ << " s, at most " << maxIterations_
            << " iterations, final residual at most " << maxFinalResidual_;
        if (nNotConverged_)
        {
            Info<< ", " << nNotConverged_ << " not converged to tolerance "
                << solverControls_.get<scalar>("tolerance");
        }
        Info<< endl;
    }

    nSolves_ = 0;
    maxIterations_ = 0;
    maxFinalResidual_ = 0;
    nNotConverged_ = 0;
    stepTime_ = 0;
}


// ************************************************************************* //
