// The standard normal draws of the plant's random models (Dryden turbulence, sensor noise):
// Boost.Random's normal distribution, a ziggurat that costs about one engine call per draw.
// Why not std::normal_distribution: libstdc++'s is Marsaglia's polar method (a logarithm and a
// square root per pair, a quarter of the pairs rejected), about twice the cost per draw, and
// the standard leaves its algorithm to each library, so the same seed could give other numbers
// with another compiler. Boost's algorithm is fixed: the same engine state gives the same
// draws everywhere. The engine stays std::mt19937_64 (seeded through std::seed_seq).
#pragma once

#include <boost/random/normal_distribution.hpp>
#include <random>

namespace quad {

using Engine = std::mt19937_64;
using StandardNormal = boost::random::normal_distribution<double>;  // N(0, 1) by default

}  // namespace quad
