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
    Foam::DSMCRandom

Description
    Small, restartable pseudo-random generator for the DSMC collision
    models: xoshiro256** (Blackman & Vigna 2018, period 2^256 - 1), seeded
    through splitmix64 from (seed, processor number, time index).

    Unlike Foam::Random its whole state (four 64-bit words) can be written
    to and read back from a dictionary as a 64-digit hexadecimal string,
    so that a restart continues exactly the same sequence.

\*---------------------------------------------------------------------------*/

#ifndef DSMCRandom_H
#define DSMCRandom_H

#include "scalar.H"
#include "label.H"
#include "string.H"
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class DSMCRandom Declaration
\*---------------------------------------------------------------------------*/

class DSMCRandom
{
    // Private Data

        uint64_t s_[4];


    // Private Member Functions

        static inline uint64_t rotl(const uint64_t x, const int k)
        {
            return (x << k) | (x >> (64 - k));
        }

        static inline uint64_t splitmix64(uint64_t& x)
        {
            uint64_t z = (x += UINT64_C(0x9E3779B97F4A7C15));
            z = (z ^ (z >> 30))*UINT64_C(0xBF58476D1CE4E5B9);
            z = (z ^ (z >> 27))*UINT64_C(0x94D049BB133111EB);
            return z ^ (z >> 31);
        }


public:

    // Constructors

        //- Construct from a seed and the stream identifiers
        DSMCRandom(const label seed = 0, const label proc = 0, const label k = 0)
        {
            reseed(seed, proc, k);
        }


    // Member Functions

        //- Reseed: independent streams for each (seed, proc, k)
        void reseed(const label seed, const label proc, const label k)
        {
            uint64_t x = uint64_t(int64_t(seed));
            uint64_t h = splitmix64(x);
            x = h ^ (uint64_t(int64_t(proc)) + UINT64_C(0x632BE59BD9B4E019));
            h = splitmix64(x);
            x = h ^ (uint64_t(int64_t(k))*UINT64_C(0xD6E8FEB86659FD93));
            for (int i = 0; i < 4; ++i)
            {
                s_[i] = splitmix64(x);
            }
        }

        //- Next 64-bit output
        inline uint64_t next()
        {
            const uint64_t result = rotl(s_[1]*5, 7)*9;
            const uint64_t t = s_[1] << 17;
            s_[2] ^= s_[0];
            s_[3] ^= s_[1];
            s_[1] ^= s_[2];
            s_[0] ^= s_[3];
            s_[2] ^= t;
            s_[3] = rotl(s_[3], 45);
            return result;
        }

        //- Uniform scalar in [0, 1) with 53 random bits
        inline scalar sample01()
        {
            return scalar(next() >> 11)*(1.0/9007199254740992.0);
        }

        //- Uniform integer in [0, n), n > 0 (floor(R n))
        inline label sampleIndex(const label n)
        {
            const label i = label(sample01()*n);
            return (i < n ? i : n - 1);
        }

        //- State as a 64-digit hexadecimal string
        string state() const
        {
            char buf[4*16 + 1];
            for (int i = 0; i < 4; ++i)
            {
                std::snprintf
                (
                    buf + 16*i, 17, "%016llx",
                    static_cast<unsigned long long>(s_[i])
                );
            }
            return string(buf);
        }

        //- Set the state from a string written by state(); false if invalid
        bool setState(const string& str)
        {
            if (str.size() != 64) return false;
            uint64_t s[4];
            for (int i = 0; i < 4; ++i)
            {
                unsigned long long v = 0;
                const std::string part(str.substr(16*i, 16));
                char* end = nullptr;
                v = std::strtoull(part.c_str(), &end, 16);
                if (!end || *end != '\0') return false;
                s[i] = uint64_t(v);
            }
            if (!(s[0] | s[1] | s[2] | s[3])) return false;
            for (int i = 0; i < 4; ++i) s_[i] = s[i];
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
