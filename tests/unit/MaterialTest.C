// Materials without silent defaults, and the rigid wall: a material must
// name every property a contact uses (validate() names the one missing),
// and a rigid wall's contacts take the particle's stiffness alone,
// 1/E* = (1 - nu^2)/E, 1/G* = 2 (2 - nu)(1 + nu)/E (Johnson, Contact
// Mechanics, 1985), checked against the Hertz contact time of an impact
// within 1%.
#include "InputError.H"
#include "TestScenes.H"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace dem;

TEST(Material, refusesAPropertyLeftUnsetNamingIt)
{
    Material m = test::dri();
    m.rollingFriction = Material::unset;
    try
    {
        m.validate("demProperties");
        FAIL() << "a material without rolling friction was accepted";
    }
    catch (const InputError& error)
    {
        EXPECT_EQ(error.entry(), "materials.DRI.rollingFriction");
        EXPECT_NE(std::string(error.what()).find("missing"), std::string::npos);
    }
    Material plain;
    plain.name = "plain";
    EXPECT_THROW(plain.validate("demProperties"), InputError);
}

TEST(Material, rigidWallTakesTheParticlesStiffnessAlone)
{
    // 1/E* = (1 - nu^2)/E of the particle, 1/G* = 2 (2 - nu)(1 + nu)/E: a
    // Hertz impact on a rigid wall lasts t_c = 2.868 (m^2/(R E*^2 v))^(1/5).
    Material rigid;
    rigid.name = "rigidWall";
    rigid.wall = true;
    rigid.rigid = true;
    rigid.restitution = 1;
    rigid.slidingFriction = 0.3;
    rigid.rollingFriction = 0;
    const Material p = test::dri(1.0);
    const MaterialTable table({p, rigid}, {}, "test");
    const double E = p.youngsModulus(), nu = p.poissonRatio;
    EXPECT_NEAR(table.pair(0, 1).effectiveYoungs, E/(1 - nu*nu), 1e-9*E);
    EXPECT_NEAR
    (
        table.pair(0, 1).effectiveShear, E/(2*(2 - nu)*(1 + nu)), 1e-9*E
    );
    const double r = 0.004, v0 = 1, mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = E/(1 - nu*nu);
    const double tc = 2.868*std::pow(mass*mass/(r*eStar*eStar*v0), 0.2);
    System system
    (
        table, test::floorOnly(1), PeriodicBoundary(), Vec3::Zero(), tc/1000,
        0.1*r
    );
    system.addParticle
    (
        0, Vec3(0, 0, 1.001*r), Vec3(0, 0, -v0), Vec3::Zero(), r, 0, 0
    );
    double contact = 0;
    for (int n = 0; n < 20000; ++n)
    {
        system.step();
        if (r - system.particles().position[0].z() > 0)
        {
            contact += tc/1000;
        }
        else if (contact > 0)
        {
            break;
        }
    }
    EXPECT_NEAR(contact/tc, 1, 0.01);
    EXPECT_NEAR(system.particles().velocity[0].z()/v0, 1, 0.01);
    Material notWall = rigid;
    notWall.wall = false;
    notWall.density = 2500;
    EXPECT_THROW(notWall.validate("demProperties"), InputError);
}
