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
    Foam::mixingStatistics

Group
    grpSolversFunctionObjects

Description
    Statistics of the size distribution any geometry needs, over the
    granular phase, written by dqmomSegregation to
    postProcessing/<name>/<startTime>/mixing.dat at every write:
    - the granular volume of each member (class or node) a,
      \f$V_a = \sum_c \alpha_c \phi_{a,c} V_c\f$ over all cells, and their
      sum: conserved in a closed domain, the inflow's integral otherwise;
    - the segregation index, the volume-weighted relative standard
      deviation of the local mean diameter d = M1/M0,
      \f[
          S = \frac{1}{\bar d}\sqrt{\frac{\sum_c \omega_c (d_c - \bar d)^2}
              {\sum_c \omega_c}},\qquad
          \bar d = \frac{\sum_c \omega_c d_c}{\sum_c \omega_c},
      \f]
      with \f$\omega_c = \alpha_c V_c\f$ over the cells with
      alpha >= alphaMin (0: well mixed);
    - per member a Lacey (1954) mixing index
      \f[
          M_a = 1 - \frac{\sigma_a^2}{p_a (1 - p_a)},\qquad
          p_a = \frac{\sum \omega_c \phi_{a,c}}{\sum \omega_c},\quad
          \sigma_a^2 = \frac{\sum \omega_c (\phi_{a,c} - p_a)^2}{\sum \omega_c},
      \f]
      with the random-mixture variance of Lacey's definition taken as 0
      (a continuum has no sampling noise): 1 well mixed, 0 fully
      segregated. For method dqmom the members are the quadrature nodes,
      whose sizes vary in space: their index measures the nodes' weights.
    Columns: t_s, granularVolume_m3, dMeanMean_mm, segregationIndex, then
    volume_<a>_m3 and lacey_<a> per member (a: the class diameter in mm
    for method classes, node<k> for dqmom).

Usage
    Written always; no entries.

References
    \verbatim
    Lacey, P.M.C. (1954). Developments in the theory of particle mixing.
        J. Appl. Chem. 4, 257-268.
    \endverbatim

SourceFiles
    mixingStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef mixingStatistics_H
#define mixingStatistics_H

#include "volFields.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class mixingStatistics Declaration
\*---------------------------------------------------------------------------*/

class mixingStatistics
{
public:

    //- One row of mixing.dat
    struct row
    {
        scalar granularVolume = 0;
        scalar meanDiameter = 0;
        scalar segregationIndex = 0;
        scalarList volumes;
        scalarList lacey;
    };

    //- The CSV header for the member names
    static string csvHeader(const wordList& memberNames);

    //- The statistics of the current state (parallel-reduced)
    static row compute
    (
        const fvMesh& mesh,
        const volScalarField& alpha,
        const PtrList<volScalarField>& weights,
        const volScalarField& dMean,
        const scalar alphaMin
    );

    //- Write a row (master: os non-null)
    static void write
    (
        OFstream* os,
        const scalar t,
        const row& r,
        const label precision
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
