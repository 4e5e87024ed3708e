// Particle and wall materials, and the interaction properties of a pair of
// materials (paper Table 1; doc/theory.md §2).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace dem
{

// Bulk properties of one material. Walls are materials too: a wall is a body
// of infinite radius and mass with its own E, nu, e, mu_s, mu_r. Nothing has
// a default: a property left unset (NaN) is refused by validate(), which
// names it. A wall's density is not used; a rigid wall (of infinite
// stiffness, so that E* and G* of its contacts are the particle's alone)
// takes no elastic property.
struct Material
{
    static constexpr double unset = std::numeric_limits<double>::quiet_NaN();

    std::string name;
    double density = unset;         // kg/m3, [1, 1e5]
    double shearModulus = unset;    // G, Pa
    double poissonRatio = unset;    // nu, [0, 0.5)
    double restitution = unset;     // e with a like material, [0, 1] (0: plastic)
    double slidingFriction = unset; // mu_s with a like material, >= 0
    double rollingFriction = unset; // mu_r with a like material, >= 0
    // A wall material's e, mu_s and mu_r are its values against particles
    // (the paper gives particle-wall properties that way).
    bool wall = false;
    bool rigid = false;             // walls only

    double youngsModulus() const
    {
        return 2*shearModulus*(1 + poissonRatio);
    }

    // Throws InputError naming `file`, the entry and its allowed range, or
    // the entry that is missing.
    void validate(const std::string& file) const;
};

// Interaction properties of an unlike pair. Unset, a particle-wall pair takes
// the wall material's values, and a pair of particle materials the
// arithmetic mean of the two.
struct InteractionOverride
{
    std::string materialA;
    std::string materialB;
    double restitution = -1;        // < 0: not set
    double slidingFriction = -1;
    double rollingFriction = -1;
};

// Coefficients of one material pair, precomputed so the contact loop only
// multiplies (see HertzMindlin.H for the force law that uses them).
struct PairCoefficients
{
    double effectiveYoungs;         // E*, 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j
    double effectiveShear;          // G*, 1/G* = 2(2-nu_i)(1+nu_i)/E_i + ...
    double restitution;             // e set for this pair
    double dampingBeta;             // beta used in 2 sqrt(5/6) beta sqrt(S m*)
    bool plastic;                   // e = 0 (HertzMindlin.H)
    double tangentialDampingRatio;  // ct/cn = sqrt(St/Sn) = sqrt(4 G*/E*)
    double slidingFriction;
    double rollingFriction;
};

// Table of PairCoefficients for every ordered pair of materials.
class MaterialTable
{
public:
    MaterialTable() = default;

    // Validates every material and override; `file` names the input for
    // error messages.
    MaterialTable
    (
        std::vector<Material> materials,
        const std::vector<InteractionOverride>& overrides,
        const std::string& file
    );

    int size() const { return int(materials_.size()); }
    const Material& material(int i) const { return materials_[i]; }
    int index(const std::string& name) const;   // -1 when unknown

    const PairCoefficients& pair(int a, int b) const
    {
        return pairs_[a*materials_.size() + b];
    }

private:
    std::vector<Material> materials_;
    std::vector<PairCoefficients> pairs_;
};

} // namespace dem
