// channelProfile: the fluid velocity along the flow (x) across the gap of a
// channel, binned in y between the walls (post/channel/GapProfile.hpp),
// against the start-up series solution of Morris, Fox and Zhu (1997) of
// the entry `flow` (post/channel/StartupFlow.hpp): Poiseuille flow driven
// by a body force F, or Couette flow under an upper plate moving at U0.
// The error is the L2 (rms) difference over the bins relative to the peak
// reference velocity at that time. Time 0 is skipped: both flows start from
// rest. Writes, with t1 the first time after 0 it runs at,
//     postProcessing/<name>/<t1>/channelProfile.dat
//         Time peakRef peakSph L2 relativeL2 maxAbs
//     postProcessing/<name>/<time>/profile.dat
//         y u uRef count      (y from the lower wall)
// check: the relative L2 error of the latest time within maxRelativeL2.
// nu is read from constant/transportProperties (nu, or mu/rho0).
//
//     flow            poiseuille;     // poiseuille | couette
//     walls           (0 0.001);      // y of the lower and upper wall surfaces [m]
//     bodyForce       1e-4;           // poiseuille: F [m/s^2] along x
//                                     //   (default the x of constant/g)
//     plateVelocity   1.25e-5;        // couette: U0 of the upper plate [m/s]
//     nTerms          200;            // series terms
//     binWidth        1;              // [l0]
//     maxRelativeL2   0.03;           // the check's limit

#include "core/error/error.hpp"
#include "core/selection/RunTimeSelection.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/channel/GapProfile.hpp"
#include "post/channel/StartupFlow.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

namespace
{

// Numbers in the description as it has always been printed: the stream's
// default 6 digits.
std::string printed(double v)
{
    std::ostringstream os;
    os << v;
    return os.str();
}

//- The reference flow of the entry `flow`, selected by its word: the
//  series solution over the gap L and its description for the tables.
class ChannelFlow
{
public:
    using Selection = RunTimeSelection<ChannelFlow, const Dictionary&, const CaseConstants&,
                                       scalar, int>;

    virtual ~ChannelFlow() = default;

    const StartupFlow& solution() const { return solution_; }
    const std::string& description() const { return description_; }

protected:
    ChannelFlow(const StartupFlow& solution, std::string description)
    :
        solution_(solution),
        description_(std::move(description))
    {}

private:
    StartupFlow solution_;
    std::string description_;
};

class Poiseuille final : public ChannelFlow
{
public:
    static constexpr const char* typeName = "poiseuille";

    Poiseuille(const Dictionary& dict, const CaseConstants& c, scalar L, int nTerms)
    :
        Poiseuille(bodyForce(dict, c), L, c.nu, nTerms)
    {}

private:
    Poiseuille(scalar F, scalar L, scalar nu, int nTerms)
    :
        ChannelFlow(StartupFlow::poiseuille(F, L, nu, nTerms),
                    "Poiseuille start-up, F = " + printed(F) + " m/s^2")
    {}

    static scalar bodyForce(const Dictionary& dict, const CaseConstants& c)
    {
        const scalar F = dict.getOrDefault<double>("bodyForce", c.g.x());
        if (F == 0) dict.fail("bodyForce", "the driving body force is zero");
        return F;
    }
};

class Couette final : public ChannelFlow
{
public:
    static constexpr const char* typeName = "couette";

    Couette(const Dictionary& dict, const CaseConstants& c, scalar L, int nTerms)
    :
        Couette(plateVelocity(dict), L, c.nu, nTerms)
    {}

private:
    Couette(scalar U0, scalar L, scalar nu, int nTerms)
    :
        ChannelFlow(StartupFlow::couette(U0, L, nu, nTerms),
                    "Couette start-up, U0 = " + printed(U0) + " m/s")
    {}

    static scalar plateVelocity(const Dictionary& dict)
    {
        const scalar U0 = dict.get<double>("plateVelocity");
        if (U0 == 0) dict.fail("plateVelocity", "the plate does not move");
        return U0;
    }
};

const ChannelFlow::Selection::Add<Poiseuille> addPoiseuille;
const ChannelFlow::Selection::Add<Couette> addCouette;

} // namespace

class ChannelProfile final : public FunctionObject
{
public:
    static constexpr const char* typeName = "channelProfile";

    ChannelProfile(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context)
    {
        const CaseConstants constants = readCaseConstants(caseDir());
        const std::vector<double> walls = dict.get<std::vector<double>>("walls");
        if (walls.size() != 2 || !(walls[1] > walls[0]))
        {
            dict.fail("walls", "expected (yLower yUpper) with yLower < yUpper");
        }
        yLower_ = walls[0];
        yUpper_ = walls[1];
        const scalar L = yUpper_ - yLower_;
        const int nTerms = dict.getOrDefault<int>("nTerms", 200);
        if (nTerms < 1) dict.fail("nTerms", "must be >= 1");
        binWidth_ = dict.getOrDefault<double>("binWidth", 1)*constants.l0;
        if (!(binWidth_ > 0)) dict.fail("binWidth", "must be > 0");
        maxRelativeL2_ = dict.getOrDefault<double>("maxRelativeL2", 0.03);
        if (!(constants.nu > 0))
        {
            throw Error("constant/transportProperties gives neither"
                        " nu nor mu > 0: the start-up solution needs the viscosity");
        }
        flow_ = ChannelFlow::Selection::New(dict, {"flow", "channel flow", ""},
                                            dict, constants, L, nTerms);
        description_ = flow_->description() + ", L = " + printed(L) + " m (walls at y = "
                     + printed(yLower_) + ", " + printed(yUpper_) + "), nu = "
                     + printed(constants.nu) + " m^2/s, " + std::to_string(nTerms)
                     + " series terms, bins " + printed(binWidth_) + " m; Morris, Fox & Zhu"
                     " (1997)";

        const StartupFlow& f = flow_->solution();
        std::cout << description_ << "\n"
                  << "    steady peak velocity " << f.steadyPeak() << " m/s, slowest"
                  << " mode decays in L^2/(pi^2 nu) = " << f.decayTime() << " s\n\n";
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        if (!(t.value > 0))
        {
            std::cout << name() << ": skipped (both flows start from rest)\n";
            sawZero_ = true;
            return;
        }
        const GapProfile p = binGapProfile(cloud, yLower_, yUpper_, binWidth_,
                                           &flow_->solution(), t.value);
        const ProfileError e = profileError(p);

        PostProcessingFile prof(caseDir(), name(), t.name, "profile.dat",
                                {"y", "u", "uRef", "count"});
        prof.comment(description_);
        prof.comment("Time = " + t.name + "; y from the lower wall, mean of the bin's"
                     " fluid particles");
        for (std::size_t b = 0; b < p.u.size(); ++b)
        {
            if (p.count[b] == 0) continue;
            prof.row({p.yMean[b] - yLower_, p.u[b], p.uRef[b], double(p.count[b])});
        }
        prof.close();

        // The series' folder is its first time after 0, as the utility's
        // always was.
        if (!dat_)
        {
            dat_.emplace(caseDir(), name(), t.name, "channelProfile.dat",
                         std::vector<std::string>{"Time", "peakRef", "peakSph", "L2",
                                                  "relativeL2", "maxAbs"},
                         8, PostProcessingFile::Writing::rowByRow);
            dat_->comment(description_);
            dat_->comment("L2: rms over the bins of u - uRef; relativeL2 = L2/peakRef");
        }
        dat_->row({t.value, e.peakRef, e.peakSph, e.l2, e.relativeL2, e.maxAbs});
        char line[160];
        std::snprintf(line, sizeof(line),
                      ": peakRef %.5g m/s, peakSph %.5g m/s, L2/peakRef %.2f %%",
                      e.peakRef, e.peakSph, 100*e.relativeL2);
        std::cout << name() << line << "\n";
        lastError_ = e.relativeL2;
        lastTime_ = t.name;
    }

    void end() override
    {
        if (!dat_)
        {
            // Only time 0 was given (a solve never runs an object at its
            // start time).
            if (sawZero_)
            {
                throw Error("no time after 0 selected (both flows start"
                            " from rest: there is nothing to compare at t = 0)");
            }
            return;
        }
        dat_->close();
        std::cout << "\nwriting " << fs::relative(dat_->path(), caseDir()).string()
                  << " and postProcessing/" << name() << "/<time>/profile.dat\n";
    }

    void check() const override
    {
        if (!(lastError_ <= maxRelativeL2_))
        {
            throw Error("L2 error " + formatFixed(100*lastError_, 2)
                        + " % of the peak velocity at time " + lastTime_
                        + " exceeds " + formatFixed(100*maxRelativeL2_, 2) + " %");
        }
    }

private:
    scalar yLower_ = 0;
    scalar yUpper_ = 0;
    scalar binWidth_ = 0;       // [m]
    scalar maxRelativeL2_ = 0.03;
    std::unique_ptr<ChannelFlow> flow_;
    std::string description_;
    std::optional<PostProcessingFile> dat_;
    bool sawZero_ = false;
    scalar lastError_ = 0;
    std::string lastTime_;
};

const FunctionObject::Selection::Add<ChannelProfile> addChannelProfile;

} // namespace functionObjects
} // namespace sph
