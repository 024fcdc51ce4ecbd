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
Application
    Test-hardSphereImpulse

Description
    Drives Foam::HardSphereImpulse (Eq. 9-13 of Tanaka et al.) directly for the
    single-collision tests (tests/test_dsmc_impulse.py). It compiles the
    library's own HardSphereImpulse.C, so it tests the same code.

    Reads commands from standard input, one per line, and prints one line
    of results (17 significant digits) per command:

      impulse e muF m1 d1 I1 U1(3) w1(3) m2 d2 I2 U2(3) w2(3) n(3)
        -> J(3) sliding U1*(3) w1*(3) U2*(3) w2*(3)
      normal gx gy gz r1 r2
        -> n(3)

\*---------------------------------------------------------------------------*/

#include "HardSphereImpulse.H"
#include "HardSphereImpulse.C"
#include <iostream>
#include <iomanip>
#include <sstream>
#include <string>

using namespace Foam;

static vector readVector(std::istream& is)
{
    double x, y, z;
    is >> x >> y >> z;
    return vector(x, y, z);
}

static void printVector(const vector& v)
{
    std::cout << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
}

int main(int argc, char* argv[])
{
    for (int argi = 1; argi < argc; ++argi)
    {
        const std::string arg(argv[argi]);
        if (arg == "-help" || arg == "-h" || arg == "--help")
        {
            std::cout
                << "Usage: Test-hardSphereImpulse < commands\n"
                << "  impulse e muF m1 d1 I1 U1(3) w1(3) m2 d2 I2 U2(3) w2(3)"
                << " n(3)\n"
                << "  normal gx gy gz r1 r2\n";
            return 0;
        }
    }

    std::cout << std::setprecision(17);
    std::string line;

    while (std::getline(std::cin, line))
    {
        std::istringstream is(line);
        std::string cmd;
        if (!(is >> cmd)) continue;

        if (cmd == "impulse")
        {
            double e, muF;
            is >> e >> muF;
            HardSphereImpulse::sphere s1, s2;
            is >> s1.m >> s1.d >> s1.I;
            s1.U = readVector(is);
            s1.omega = readVector(is);
            is >> s2.m >> s2.d >> s2.I;
            s2.U = readVector(is);
            s2.omega = readVector(is);
            const vector n(readVector(is));
            if (!is)
            {
                std::cout << "error: bad impulse line" << std::endl;
                return 1;
            }

            const HardSphereImpulse model(e, muF);
            bool sliding = false;
            const vector J(model.impulse(s1, s2, n, &sliding));
            HardSphereImpulse::applyToFirst(s1, n, J);
            HardSphereImpulse::applyToSecond(s2, n, J);

            std::cout << "J";
            printVector(J);
            std::cout << ' ' << (sliding ? 1 : 0);
            printVector(s1.U);
            printVector(s1.omega);
            printVector(s2.U);
            printVector(s2.omega);
            std::cout << std::endl;
        }
        else if (cmd == "normal")
        {
            const vector g(readVector(is));
            double r1, r2;
            is >> r1 >> r2;
            std::cout << "n";
            printVector(HardSphereImpulse::sampleNormal(g, r1, r2));
            std::cout << std::endl;
        }
        else
        {
            std::cout << "error: unknown command " << cmd << std::endl;
            return 1;
        }
    }

    return 0;
}
