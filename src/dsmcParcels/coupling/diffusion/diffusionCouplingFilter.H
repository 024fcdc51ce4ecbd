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
-------------------------------------------------------------------------------
Class
    Foam::couplingFilters::diffusion

Description
    Coupling filter by implicit diffusion on the mesh (cf. Sun & Xiao 2015,
    diffusion-based coarse graining; CFDEM's constDiffSmoothing; NGA2's
    implicit-diffusion filter).  A field phi per unit volume is filtered by
    nSteps implicit diffusion steps,

        (I - kappa L) phi_{k+1} = phi_k,   kappa = width^2/(2 nSteps),

    with L the mesh Laplacian (Gauss linear uncorrected: a symmetric
    M-matrix, so the filter keeps a field non-negative and is self-adjoint
    in the volume-weighted inner product, which is what makes the
    momentum the gas and the parcels exchange cancel).  On a uniform
    periodic mesh each step's kernel has second moment 2 kappa along each
    direction, exactly on the discrete mesh too, so the whole filter's
    kernel has variance width^2 per direction: width is the kernel's
    standard deviation [m] (for many steps the kernel tends to the
    Gaussian, whose FWHM is 2.355 width).  Its fourth moment per direction
    is 3 width^4 (1 + 1/nSteps) + width^2 h^2 on a mesh of spacing h.  The
    filter acts along the mesh's solution directions only: in the plane on
    a 2D (one cell thick, empty) mesh, in all three on a 3D one.

    nSteps 2 is the default: the fewest steps whose kernel is bounded at
    its centre in 2D and 3D (one step's is the Green's function of
    1 - kappa Laplacian, log- or 1/r-singular there, so on the mesh it
    keeps a grid-dependent share in the source cell), and the solves are
    most of the filter's cost, which grows with width/h.

    Each step is solved to the solver's tolerance, and the field is then
    updated conservatively, phi_{k+1} = phi_k + kappa L phi_f with phi_f the
    solution: that is phi_f plus the solve's residual over the cell volume,
    and its volume integral is phi_k's to round-off whatever the tolerance
    (the face fluxes of L cancel in the domain sum), serial or decomposed.

        couplingFilter
        {
            type            diffusion;
            width           0.005;      // the kernel's standard deviation [m]
            nSteps          2;          // optional (default 2)
            solver                      // optional (these are the defaults)
            {
                solver          PCG;
                preconditioner  DIC;
                tolerance       1e-6;
                relTol          0;
            }
        }

    Refused (FatalIOError): a width that is not positive, or larger than
    half the box's smallest extent along a solution direction (the kernel
    would wrap around the periodic box onto itself).  A width below the
    mean cell size is warned about: it then filters almost nothing.

SourceFiles
    diffusionCouplingFilter.C

\*---------------------------------------------------------------------------*/

#ifndef diffusionCouplingFilter_H
#define diffusionCouplingFilter_H

#include "couplingFilter.H"
#include "fvMatrices.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingFilters
{

/*---------------------------------------------------------------------------*\
                          Class diffusion Declaration
\*---------------------------------------------------------------------------*/

class diffusion
:
    public couplingFilter
{
    // Private data

        //- The kernel's standard deviation along each direction [m]
        const scalar width_;

        //- Implicit diffusion steps, kappa = width^2/(2 nSteps) each
        const label nSteps_;

        //- Linear solver controls of each step
        dictionary solverControls_;

        //- The field a step solves for
        volScalarField work_;

        //- I - kappa L, assembled once (times the cell volumes)
        autoPtr<fvScalarMatrix> matrix_;

        //- The same with the coupled patches' diagonal part added, as the
        //  linear solver and the conservative update take it
        autoPtr<lduMatrix> solveMatrix_;

        //- The coupled patches of the work field (cyclic, processor)
        lduInterfaceFieldPtrsList interfaces_;

        //- The linear solver, built once for the matrix (its coarse levels
        //  too, for GAMG)
        autoPtr<lduMatrix::solver> solver_;


        // Work since the last report

            label nSolves_ = 0;
            label maxIterations_ = 0;
            scalar maxFinalResidual_ = 0;
            label nNotConverged_ = 0;
            scalar stepTime_ = 0;

        //- Wall-clock time of the solves since the start [s]
        scalar wallTime_ = 0;

        //- The clock the solves are timed with
        clockTime clock_;


    // Private Member Functions

        //- The width from the dictionary, checked against the mesh
        scalar readWidth() const;

        //- The number of steps from the dictionary, checked
        label readSteps() const;

        //- Filter a cell field per unit volume in place
        virtual void filterInPlace(scalarField& field);


public:

    //- Runtime type information
    TypeName("diffusion");


    // Constructors

        //- Construct from the mesh and the couplingFilter dictionary
        diffusion(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    virtual ~diffusion() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        //- The kernel's standard deviation [m]
        scalar width() const
        {
            return width_;
        }

        //- The steps, solves, iterations, residuals and wall-clock time
        //  since the last call
        virtual void report();

        //- Wall-clock time spent filtering since the start [s]
        virtual scalar wallTime() const
        {
            return wallTime_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingFilters
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
