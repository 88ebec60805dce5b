#include "setup/regions/Region.hpp"
#include "setupTestTools.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

using namespace sph;
using test::regionFromText;

namespace
{

const scalar l0 = 1e-4;

std::vector<Vector3> fill(const Region& region)
{
    return region.points(LatticeType::cubic, Vector3::Zero(), l0);
}

scalar relativeCountError(const Region& region, std::size_t count)
{
    return std::abs(count*std::pow(l0, 3)/region.volume() - 1);
}

const char* flagshipSector =
    "sector\n"
    "{\n"
    "    type        annularSector;\n"
    "    kind        fluid;\n"
    "    centre      (0 0 0);\n"
    "    axis        (0 0 1);\n"
    "    radialRange (0.031 0.035);\n"
    "    angleRange  (0 9);\n"
    "    axialRange  (-0.0004 0);\n"
    "}\n";

} // namespace

TEST(Region, registersEveryShapeType)
{
    const std::vector<std::string> types = Region::Selection::words();
    for (const char* t : {"annularSector", "box", "cylinder", "ellipsoid", "sphere"})
    {
        EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
    }
}

TEST(Region, alignedBoxHoldsExactlyVolumeOverCellVolume)
{
    const auto box = regionFromText
    (
        "tank { type box; kind fluid; min (-0.0003 0.0001 0); max (0.0009 0.0008 0.0005); }"
    );
    const auto points = fill(*box);
    EXPECT_EQ(points.size(), static_cast<std::size_t>(std::lround(box->volume()/std::pow(l0, 3))));
    for (const Vector3& x : points) EXPECT_TRUE(box->contains(x));
    EXPECT_NEAR(test::minPairDistance(points), l0, 1e-12);
}

TEST(Region, flagshipSectorCountWithinTwoPercentOfVolumeOverCellVolume)
{
    // Polar lattice: the rings' arc lengths sum to the area exactly
    // (midpoint rule of a linear integrand); only the rounding to whole
    // particles per ring (at most 1/2 of about 50 per ring) remains.
    const auto sector = regionFromText(flagshipSector);
    EXPECT_EQ(sector->lattice(LatticeType::cubic), LatticeType::polar);
    const auto points = fill(*sector);
    EXPECT_LT(relativeCountError(*sector, points.size()), 0.02);
    for (const Vector3& x : points) EXPECT_TRUE(sector->contains(x));
    EXPECT_GT(test::minPairDistance(points), 0.95*l0);
}

TEST(Region, polarCylinderCountWithinRingRoundingBound)
{
    // Per layer the rings sum to pi R^2/l0^2 before rounding; rounding each
    // of the R/l0 rings by at most 1/2 bounds the error by l0/(2 pi R).
    const auto jet = regionFromText
    (
        "jet { type cylinder; kind fluid; point1 (0 0 0); point2 (0.001 0 0);"
        " radius 0.001; lattice polar; }"
    );
    const auto points = fill(*jet);
    const scalar bound = l0/(2*pi*0.001);
    EXPECT_LT(relativeCountError(*jet, points.size()), bound);
    for (const Vector3& x : points) EXPECT_TRUE(jet->contains(x));
    EXPECT_GT(test::minPairDistance(points), 0.5*l0);
}

TEST(Region, sphereAndEllipsoidCountsWithinTwoPercentAtSeveralOffsets)
{
    // Rigorous: every inside point's cell lies in the body grown by
    // sqrt(3)/2 l0, and every cell of the body shrunk by that much has its
    // centre inside. In practice the boundary term mostly cancels: the
    // lattice-point estimate O((l0/R)^(3/2)) is 1.7 % at R = 15 l0.
    const scalar R = 15*l0;
    const scalar shell = std::sqrt(3.0)/2*l0;
    for (int i = 0; i < 6; ++i)
    {
        const Vector3 c = l0*Vector3(0.13*i, 0.29*i - 0.4, 0.07*i*i);
        const std::string centre = "centre (" + std::to_string(c.x()) + " "
                                 + std::to_string(c.y()) + " " + std::to_string(c.z()) + ");";

        const auto drop = regionFromText("drop { type sphere; kind fluid; radius 0.0015; " + centre + " }");
        const std::size_t n = fill(*drop).size();
        EXPECT_LT(relativeCountError(*drop, n), 0.02) << "offset " << i;
        EXPECT_GE(n*std::pow(l0, 3), 4.0/3.0*pi*std::pow(R - shell, 3));
        EXPECT_LE(n*std::pow(l0, 3), 4.0/3.0*pi*std::pow(R + shell, 3));

        const auto ell = regionFromText
        (
            "ell { type ellipsoid; kind fluid; radii (0.00165 0.0015 0.00135); " + centre + " }"
        );
        EXPECT_LT(relativeCountError(*ell, fill(*ell).size()), 0.02) << "offset " << i;
    }
}

TEST(Region, hcpSphereVolumePerParticleWithinTwoPercent)
{
    const auto drop = regionFromText
    (
        "drop { type sphere; kind fluid; centre (0.00003 0 0.00001); radius 0.0015; lattice hcp; }"
    );
    EXPECT_EQ(drop->lattice(LatticeType::cubic), LatticeType::hcp);
    const auto points = fill(*drop);
    EXPECT_NEAR(drop->volume()/(points.size()*std::pow(l0, 3)), 1, 0.02);
    EXPECT_NEAR(test::minPairDistance(points), hcpNearestDistance(l0), 1e-12);
}

TEST(Region, sectorIsSeamlessUnderRotationByItsAngle)
{
    const auto sector = regionFromText(flagshipSector);
    const std::vector<Vector3> inside = fill(*sector);
    const scalar span = 9*pi/180;

    // The sector and its copies rotated by -span (index 0) and +span (2).
    std::vector<Vector3> all;
    std::vector<int> copyOf;
    for (int copy = 0; copy < 3; ++copy)
    {
        const Eigen::AngleAxisd rotation((copy - 1)*span, Vector3::UnitZ());
        for (const Vector3& x : inside)
        {
            all.push_back(rotation*x);
            copyOf.push_back(copy);
        }
    }

    // Distance to the sides at angle 0 and at angle span.
    const auto sideDistance = [span](const Vector3& x, int side)
    {
        const scalar theta = std::atan2(x.y(), x.x());
        return x.head<2>().norm()*std::sin(side == 0 ? theta : span - theta);
    };

    int nearSide = 0;
    int onSideRing = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        if (copyOf[i] != 1) continue;
        for (int side = 0; side < 2; ++side)
        {
            const scalar d = sideDistance(all[i], side);
            if (d > 1.5*l0) continue;
            ++nearSide;
            const scalar nearest = test::nearestDistance(all[i], all, i);
            EXPECT_GE(nearest, 0.8*l0);
            EXPECT_LE(nearest, 1.25*l0);

            if (d > l0) continue;
            // The particle of its ring next to this side: its nearest
            // neighbour across the seam, in the copy beyond that side.
            ++onSideRing;
            const int across = side == 0 ? 0 : 2;
            scalar crossNearest = 1;
            for (std::size_t j = 0; j < all.size(); ++j)
            {
                if (copyOf[j] == across)
                {
                    crossNearest = std::min(crossNearest, (all[j] - all[i]).norm());
                }
            }
            EXPECT_GE(crossNearest, 0.8*l0);
            EXPECT_LE(crossNearest, 1.25*l0);
        }
    }
    // One particle per ring (40), layer (4) and side (2) next to the side.
    EXPECT_EQ(onSideRing, 2*40*4);
    EXPECT_GT(nearSide, onSideRing);
}

TEST(Region, rigidRotationGivesOmegaRTangentialPlusRadialVelocity)
{
    const auto film = regionFromText
    (
        "film { type annularSector; kind fluid; centre (0 0 0); axis (0 0 1);"
        " radialRange (0.031 0.032); angleRange (0 9); axialRange (0 0.0002);"
        " velocity { type rigidRotation; axis (0 0 1); centre (0 0 0); rpm 2500;"
        " radialVelocity 1.0; } }"
    );
    const scalar omega = 2500*2*pi/60;
    EXPECT_NEAR(film->velocity().omega().z(), omega, 1e-12);
    const auto points = fill(*film);
    ASSERT_FALSE(points.empty());
    for (const Vector3& x : points)
    {
        const Vector3 u = film->velocity()(x);
        const Vector3 radial = Vector3(x.x(), x.y(), 0).normalized();
        const Vector3 tangential = Vector3::UnitZ().cross(radial);
        EXPECT_NEAR(u.dot(tangential), omega*x.head<2>().norm(), 1e-9);
        EXPECT_NEAR(u.dot(radial), 1.0, 1e-12);
        EXPECT_NEAR(u.z(), 0, 1e-12);
    }
}

TEST(Region, rigidRotationAcceptsOmegaAndAxialVelocity)
{
    const auto disk = regionFromText
    (
        "disk { type box; kind solid; min (0 0 0); max (0.001 0.001 0.001);"
        " velocity { type rigidRotation; axis (0 0 2); centre (0.0005 0 0); omega 100;"
        " axialVelocity 0.5; } }"
    );
    const Vector3 x(0.0005, 0.0003, 0.0002);
    const Vector3 u = disk->velocity()(x);
    EXPECT_NEAR(u.x(), -100*0.0003, 1e-12);
    EXPECT_NEAR(u.y(), 0, 1e-12);
    EXPECT_NEAR(u.z(), 0.5, 1e-12);
}

TEST(Region, axisymmetricStrainIsTheDivergenceFreeL2Flow)
{
    // u = (s/2)(3 (d . n) n - d): stretching at s along n, contraction at
    // s/2 across; the velocity gradient is constant, its trace zero.
    const auto drop = regionFromText
    (
        "drop { type sphere; kind fluid; centre (0.001 0 0); radius 0.0004;"
        " velocity { type axisymmetricStrain; axis (2 0 0); centre (0.001 0 0);"
        " strainRate 130; } }"
    );
    const sph::InitialVelocity& v = drop->velocity();
    EXPECT_NEAR(v(Vector3(0.0013, 0, 0)).x(), 130*0.0003, 1e-12);
    const Vector3 across = v(Vector3(0.001, 0.0002, -0.0001));
    EXPECT_NEAR(across.x(), 0, 1e-12);
    EXPECT_NEAR(across.y(), -65*0.0002, 1e-12);
    EXPECT_NEAR(across.z(), 65*0.0001, 1e-12);
    // Divergence by central differences at an arbitrary point.
    const Vector3 x(0.0011, 0.00007, -0.00013);
    const scalar d = 1e-6;
    scalar divergence = 0;
    for (int i = 0; i < 3; ++i)
    {
        const Vector3 e = d*Vector3::Unit(i);
        divergence += (v(x + e)(i) - v(x - e)(i))/(2*d);
    }
    EXPECT_NEAR(divergence, 0, 1e-9);
}

TEST(Region, rigidRotationNeedsExactlyOneOfRpmAndOmega)
{
    for (const char* speeds : {"rpm 100; omega 3;", ""})
    {
        try
        {
            regionFromText
            (
                std::string("disk { type box; kind solid; min (0 0 0); max (1 1 1);"
                            " velocity { type rigidRotation; axis (0 0 1); ") + speeds + " } }"
            );
            FAIL() << "expected an error for '" << speeds << "'";
        }
        catch (const IOError& e)
        {
            EXPECT_NE(std::string(e.what()).find("exactly one"), std::string::npos) << e.what();
        }
    }
}

TEST(Region, uniformVelocityIsTheGivenValue)
{
    const auto tank = regionFromText
    (
        "tank { type box; kind fluid; min (0 0 0); max (1 1 1);"
        " velocity { type uniform; value (1 -2 3); } }"
    );
    EXPECT_EQ(tank->velocity()(Vector3(0.3, 0.2, 0.1)), Vector3(1, -2, 3));
    const auto still = regionFromText("tank { type box; kind inflow; min (0 0 0); max (1 1 1); }");
    EXPECT_EQ(still->velocity()(Vector3(0.3, 0.2, 0.1)), Vector3::Zero());
    EXPECT_EQ(still->kind(), ParticleKind::inflow);
}

TEST(Region, unknownTypeListsEveryValidTypeAtTheTypeEntry)
{
    try
    {
        regionFromText("blob\n{\n    type torus;\n    kind fluid;\n}\n");
        FAIL() << "expected an error";
    }
    catch (const IOError& e)
    {
        const std::string msg = e.what();
        EXPECT_EQ(e.keyword(), "type");
        EXPECT_EQ(e.where().line, 3);
        EXPECT_NE(msg.find("particleSetupDict:3"), std::string::npos) << msg;
        EXPECT_NE(msg.find("torus"), std::string::npos) << msg;
        for (const std::string& t : Region::Selection::words())
        {
            EXPECT_NE(msg.find(t), std::string::npos) << t << " missing in: " << msg;
        }
    }
}

TEST(Region, polarLatticeOnlyForBodiesOfRevolution)
{
    EXPECT_THROW
    (
        regionFromText("tank { type box; kind fluid; min (0 0 0); max (1 1 1); lattice polar; }"),
        IOError
    );
    const auto jet = regionFromText
    (
        "jet { type cylinder; kind fluid; point1 (0 0 0); point2 (1 0 0); radius 1; }"
    );
    EXPECT_EQ(jet->lattice(LatticeType::hcp), LatticeType::hcp);
}

struct BadEntry
{
    const char* region;     // a region with one bad entry on line 3
    const char* keyword;
};

class RegionRejects : public ::testing::TestWithParam<BadEntry> {};

TEST_P(RegionRejects, geometricNonsenseAtItsFileAndLine)
{
    const BadEntry& bad = GetParam();
    try
    {
        regionFromText(bad.region);
        FAIL() << "expected an error for " << bad.region;
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), bad.keyword) << e.what();
        EXPECT_EQ(e.where().line, 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("particleSetupDict:3"), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P
(
    Region,
    RegionRejects,
    ::testing::Values
    (
        BadEntry{"drop { type sphere; kind fluid; centre (0 0 0);\n\n radius -0.001; }", "radius"},
        BadEntry{"drop { type sphere; kind fluid; centre (0 0 0);\n\n radius 0; }", "radius"},
        BadEntry{"b { type box; kind fluid; min (0 0 0);\n\n max (1 0 1); }", "max"},
        BadEntry{"c { type cylinder; kind fluid; point1 (1 2 3); radius 1;\n\n point2 (1 2 3); }", "point2"},
        BadEntry{"e { type ellipsoid; kind fluid; centre (0 0 0);\n\n radii (1 -1 1); }", "radii"},
        BadEntry{"s { type annularSector; kind solid; centre (0 0 0); axis (0 0 1);\n\n"
                 " radialRange (0.035 0.031); angleRange (0 9); axialRange (0 1); }", "radialRange"},
        BadEntry{"s { type annularSector; kind solid; centre (0 0 0); axis (0 0 1);\n\n"
                 " radialRange (0.031 0.035);  angleRange (0 361); axialRange (0 1); }", "angleRange"},
        BadEntry{"s { type annularSector; kind solid; centre (0 0 0); axis (0 0 1);\n\n"
                 " radialRange (0.031 0.035);  angleRange (9 9); axialRange (0 1); }", "angleRange"},
        BadEntry{"s { type annularSector; kind solid; centre (0 0 0); radialRange (1 2);\n\n"
                 " axis (0 0 0); angleRange (0 9); axialRange (0 1); }", "axis"},
        BadEntry{"s { type annularSector; kind solid; centre (0 0 0); radialRange (1 2);\n\n"
                 " axis (0 0 1); referenceDirection (0 0 3); angleRange (0 9); axialRange (0 1); }",
                 "referenceDirection"},
        BadEntry{"s { type sphere; centre (0 0 0); radius 1;\n\n kind liquid; }", "kind"}
    )
);

TEST(Region, perturbedCylinderKeepsVolumeAndFollowsItsMode)
{
    // R = 10 l0, L = 120 l0, three waves of 10 %.
    const auto jet = regionFromText
    (
        "jet { type cylinder; kind fluid; point1 (0 0 0); point2 (0.012 0 0); radius 0.001;"
        " surfacePerturbation { type mode; amplitude 0.1; waves 3; } }"
    );
    const auto points = fill(*jet);
    EXPECT_LT(relativeCountError(*jet, points.size()), 0.01) << points.size();

    // The slices at a bulge (s = 0) and a neck (s = L/6) hold R0^2 (1 +- eps)^2
    // of the mean, R0 = R/sqrt(1 + eps^2/2).
    std::size_t bulge = 0, neck = 0;
    for (const Vector3& x : points)
    {
        if (x.x() < 4*l0 || x.x() > 0.012 - 4*l0) ++bulge;
        if (std::abs(x.x() - 0.002) < 4*l0) ++neck;
    }
    const scalar R0squared = 1/(1 + 0.5*0.01);
    const scalar perSlice = pi*1e-6/(l0*l0);        // pi R^2/l0^2
    EXPECT_NEAR(bulge/(8*perSlice), R0squared*std::pow(1.1, 2), 0.03);
    EXPECT_NEAR(neck/(8*perSlice), R0squared*std::pow(0.9, 2), 0.03);
}

TEST(Region, randomSurfacePerturbationIsReproducibleAndKeepsVolume)
{
    const char* text =
        "jet { type cylinder; kind fluid; point1 (0 0 0); point2 (0.012 0 0); radius 0.001;"
        " surfacePerturbation { type random; amplitude 0.05; modes 20; seed %d; } }";
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, text, 7);
    const auto a = fill(*regionFromText(buffer));
    const auto b = fill(*regionFromText(buffer));
    std::snprintf(buffer, sizeof buffer, text, 8);
    const auto c = fill(*regionFromText(buffer));
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_LT(relativeCountError(*regionFromText(buffer), a.size()), 0.01) << a.size();
    EXPECT_LT(relativeCountError(*regionFromText(buffer), c.size()), 0.01) << c.size();
}

TEST(Region, surfacePerturbationRejectsAVanishingRadiusAndThePolarLattice)
{
    const std::string cylinder =
        "jet { type cylinder; kind fluid; point1 (0 0 0); point2 (0.012 0 0); radius 0.001;\n";
    try
    {
        regionFromText(cylinder + "surfacePerturbation\n{ type random; modes 50;\n amplitude 0.2; } }");
        FAIL() << "expected an error: amplitude sqrt(2 modes) = 2";
    }
    catch (const IOError& e)
    {
        EXPECT_EQ(e.keyword(), "amplitude") << e.what();
        EXPECT_EQ(e.where().line, 4) << e.what();
    }
    EXPECT_THROW(regionFromText(cylinder + "lattice polar;"
                                " surfacePerturbation { type mode; amplitude 0.1; waves 3; } }"),
                 IOError);
    EXPECT_THROW(regionFromText(cylinder + "surfacePerturbation { type mode; amplitude 0.1; } }"),
                 IOError);
}
