// Particle and wall materials, and the interaction properties of a pair of
// materials (paper Table 1; SPEC section 2).
#pragma once

#include <string>
#include <vector>

namespace dem
{

// Bulk properties of one material. Walls are materials too: a wall is a body
// of infinite radius and mass with its own E, nu, e, mu_s, mu_r.
struct Material
{
    std::string name;
    double density = 3500;          // kg/m3
    double shearModulus = 1e7;      // G, Pa
    double poissonRatio = 0.25;     // nu, [0, 0.5)
    double restitution = 0.5;       // e with a like material, (0, 1]
    double slidingFriction = 0.5;   // mu_s with a like material, >= 0
    double rollingFriction = 0.05;  // mu_r with a like material, >= 0
    // A wall material's e, mu_s and mu_r are its values against particles
    // (the paper gives particle-wall properties that way).
    bool wall = false;

    double youngsModulus() const
    {
        return 2*shearModulus*(1 + poissonRatio);
    }

    // Throws InputError naming `file`, the entry and its allowed range.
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
