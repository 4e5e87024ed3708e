// A class of particle size in the mix: its diameter, its share of the
// inserted mass and its material (an index of the MaterialTable).
#pragma once

#include <string>

namespace dem
{

struct SizeClass
{
    std::string name;
    double diameter;
    double massFraction;
    int material;
};

} // namespace dem
