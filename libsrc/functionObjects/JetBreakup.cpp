// jetBreakup: the Rayleigh-Plateau break-up of a liquid jet periodic along
// its axis (the fluid particles; the rules and the entries are in
// post/jet/JetBreakup.hpp): per time the drops, the neck and bulge radius
// of the radius profile along the axis and the amplitude of one mode; at
// the end the growth rate of that mode fitted over its linear phase
// against Rayleigh's inviscid dispersion relation, and the drop count
// against the fastest-growing mode's L/lambda_opt. Reads rho0 and sigma
// from constant/transportProperties, the periodic pair along the jet from
// constant/sphProperties. Writes, with t0 the first time it runs at,
//     postProcessing/<name>/<t0>/jetBreakup.dat
//         Time drops dropsOverPrediction neckMin neckMax amplitude satellites
//     row by row with the set-up and the theory in its header, and at the
//     end once more, whole, with the fitted growth rate added (it needs
//     every time);
//     postProcessing/<name>/<t0>/growthRate.dat
//         Time theory fit: the amplitude lines of Rayleigh's rate and of
//         the fitted one, for the plot, at the end.
// check: at the last time the jet has broken up and the count of main
// drops (satellites left out) is within 25 % of L/lambda_opt.

#include "core/error/error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "post/jet/JetBreakup.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

namespace
{

std::string sci(double v) { return formatScientific(v, 4); }

std::vector<Vector3> fluidPositions(const ParticleCloud& cloud)
{
    std::vector<Vector3> p;
    p.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] == ParticleKind::fluid) p.push_back(cloud.positions[i]);
    }
    return p;
}

} // namespace

class JetBreakup final : public FunctionObject
{
public:
    static constexpr const char* typeName = "jetBreakup";

    JetBreakup(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        c_(readCaseConstants(caseDir())),
        sigma_(readSurfaceTension(caseDir(), "the jet's theory")),
        sphProperties_(Dictionary::fromFile(caseDir()/"constant"/"sphProperties")),
        settings_(JetBreakupSettings::read(dict, sphProperties_, c_.l0))
    {}

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const std::vector<Vector3> points = fluidPositions(cloud);
        if (!jet_)
        {
            settings_.placeSideA(sphProperties_, points);
            jet_.emplace(settings_);
        }
        const JetState& st = jet_->analyse(points);
        if (t_.empty())
        {
            R_ = st.meanRadius;
            prediction_ = jet_->settings().length*rayleighFastestKR/(2*pi*R_);
        }
        if (!st.intact && !breakup_) breakup_ = t_.size();
        t_.push_back(t.value);
        drops_.push_back(double(st.mainDrops()));
        satellites_.push_back(double(st.satellites));
        ratio_.push_back(double(st.mainDrops())/prediction_);
        neckMin_.push_back(st.neckMin);
        neckMax_.push_back(st.neckMax);
        amplitude_.push_back(st.amplitude);
        lastDrops_ = st.dropParticles;

        // The header needs the first time's radius and mode (waves 0 is
        // set by the first analysis).
        if (!dat_)
        {
            dat_.emplace(caseDir(), name(), context().startTime, "jetBreakup.dat", columns(), 8,
                         PostProcessingFile::Writing::rowByRow);
            writeHeader(*dat_, "");
        }
        dat_->row(row(t_.size() - 1));

        std::cout << name() << ": drops " << st.mainDrops()
                  << (st.satellites ? " + " + std::to_string(st.satellites) + " satellites" : "")
                  << (st.intact ? " (jet unbroken)" : "") << ", neck "
                  << formatFixed(st.neckMin/c_.l0, 2) << " - "
                  << formatFixed(st.neckMax/c_.l0, 2) << " l0, amplitude "
                  << formatFixed(st.amplitude, 4) << "\n";
    }

    void end() override
    {
        // A solve may end before the first time it runs at.
        if (!dat_) return;
        dat_->close();

        const JetBreakupSettings& s = jet_->settings();
        const std::size_t breakup = breakup_.value_or(t_.size());
        const GrowthFit fit = fitGrowthRate(t_, amplitude_, s.fitLow, s.fitHigh, breakup);
        const std::string measured = measuredText(fit);

        PostProcessingFile dat(caseDir(), name(), context().startTime, "jetBreakup.dat",
                               columns());
        writeHeader(dat, measured);
        for (std::size_t i = 0; i < t_.size(); ++i) dat.row(row(i));
        dat.close();

        writeGrowthRate(fit, measured);

        std::cout << "\n" << setupText() << "\n" << theoryText() << "\n" << measured << "\n";
        if (breakup_)
        {
            std::cout << "Break-up (no unbroken jet left) at t = " << t_[*breakup_] << " s\n";
        }
        else
        {
            std::cout << "The jet has not broken up by t = " << t_.back() << " s\n";
        }
        std::cout << "Main drops at t = " << t_.back() << " s: " << drops_.back()
                  << " (and " << satellites_.back() << " satellites) against L/lambda_opt = "
                  << formatFixed(prediction_, 3) << " (ratio " << formatFixed(ratio_.back(), 3)
                  << ")";
        if (!lastDrops_.empty())
        {
            std::cout << "; particles per drop:";
            for (std::size_t n : lastDrops_) std::cout << " " << n;
        }
        std::cout << "\n\nwriting " << fs::relative(dat.path(), caseDir()).string() << "\n";
    }

    void check() const override
    {
        const bool broken = breakup_.has_value();
        const bool countOk = std::abs(ratio_.back() - 1) <= 0.25;
        std::cout << name() << ": jet broken up " << (broken ? "yes" : "no")
                  << ", main drop count within 25 % of L/lambda_opt " << (countOk ? "yes" : "no")
                  << "\n";
        if (!broken || !countOk)
        {
            throw Error(name() + ": " + (broken ? "" : "no break-up; ")
                        + formatFixed(drops_.back(), 0) + " main drops against "
                        + formatFixed(prediction_, 3) + " predicted");
        }
    }

private:
    CaseConstants c_;
    scalar sigma_;
    Dictionary sphProperties_;          // to place side A at the first time
    JetBreakupSettings settings_;
    std::optional<JetBreakupAnalyser> jet_;
    scalar R_ = 0;                      // the first time's mean radius
    scalar prediction_ = 0;             // L/lambda_opt
    std::optional<std::size_t> breakup_;    // first time without the unbroken jet
    std::vector<double> t_, drops_, satellites_, ratio_, neckMin_, neckMax_, amplitude_;
    std::vector<std::size_t> lastDrops_;
    std::optional<PostProcessingFile> dat_;     // the table as it grows

    static std::vector<std::string> columns()
    {
        return {"Time", "drops", "dropsOverPrediction", "neckMin", "neckMax", "amplitude",
                "satellites"};
    }

    std::vector<double> row(std::size_t i) const
    {
        return {t_[i], drops_[i], ratio_[i], neckMin_[i], neckMax_[i], amplitude_[i],
                satellites_[i]};
    }

    //- k of the mode followed.
    scalar waveNumber() const
    {
        return 2*pi*jet_->settings().waves/jet_->settings().length;
    }

    scalar theoryRate() const
    {
        return rayleighGrowthRate(sigma_, c_.rho0, R_, waveNumber()*R_);
    }

    std::string setupText() const
    {
        const JetBreakupSettings& s = jet_->settings();
        std::ostringstream os;
        os << "jet: " << s.length << " m periodic along (" << s.axis.transpose()
           << "), R = " << sci(R_) << " m (" << formatFixed(R_/c_.l0, 2)
           << " l0, from the particle volume), l0 = " << c_.l0 << " m, rho0 = " << c_.rho0
           << ", sigma = " << sigma_;
        return os.str();
    }

    std::string theoryText() const
    {
        const JetBreakupSettings& s = jet_->settings();
        const scalar kR = waveNumber()*R_;
        const scalar scale = std::sqrt(sigma_/(c_.rho0*R_*R_*R_));
        const scalar omega = theoryRate();
        std::ostringstream os;
        os << "Rayleigh (inviscid): lambda_opt = 2 pi R/" << rayleighFastestKR << " = "
           << sci(2*pi*R_/rayleighFastestKR) << " m, L/lambda_opt = "
           << formatFixed(prediction_, 3) << " drops; omega at kR = " << formatFixed(kR, 4)
           << " (" << s.waves << " waves): " << sci(omega) << " 1/s = "
           << formatFixed(omega/scale, 4) << " sqrt(sigma/(rho0 R^3)); fastest "
           << sci(rayleighGrowthRate(sigma_, c_.rho0, R_, rayleighFastestKR)) << " 1/s";
        return os.str();
    }

    std::string measuredText(const GrowthFit& fit) const
    {
        const JetBreakupSettings& s = jet_->settings();
        std::ostringstream os;
        if (fit.valid)
        {
            os << "measured growth rate " << sci(fit.rate) << " 1/s (error "
               << formatFixed(100*(fit.rate/theoryRate() - 1), 1) << " %) from "
               << fit.samples << " samples, t = " << fit.tStart << " - " << fit.tEnd
               << " s, amplitude " << s.fitLow << " - " << s.fitHigh;
        }
        else
        {
            os << "no growth rate: fewer than 3 samples before break-up with the amplitude"
                  " in " << s.fitLow << " - " << s.fitHigh;
        }
        return os.str();
    }

    //- measured: the fit's line, or empty while the times come in.
    void writeHeader(PostProcessingFile& dat, const std::string& measured) const
    {
        const JetBreakupSettings& s = jet_->settings();
        dat.comment(setupText());
        dat.comment(theoryText());
        if (!measured.empty()) dat.comment(measured);
        dat.comment("drops: the main drops, finite structures of >= "
                    + std::to_string(s.minDropParticles) + " particles (linking length "
                    + formatFixed(s.linkingLength, 2) + " l0, across the periodic ends) and of"
                    " at least a quarter of one fastest-mode wavelength's particles;"
                    " satellites: the smaller ones; dropsOverPrediction = drops/(L/lambda_opt)");
        dat.comment("neckMin, neckMax: smallest and largest radius of the profile [m];"
                    " amplitude: relative, of the mode of " + std::to_string(s.waves)
                    + " waves");
    }

    // Lines through the fit's mid point (without a fit, the theory's through
    // the first sample).
    void writeGrowthRate(const GrowthFit& fit, const std::string& measured) const
    {
        PostProcessingFile growth(caseDir(), name(), context().startTime, "growthRate.dat",
                                  {"Time", "theory", "fit"});
        growth.comment(theoryText());
        growth.comment(measured);
        growth.comment("amplitude lines: theory a_m exp(omega (t - t_m)), fit a_m exp(rate"
                       " (t - t_m)), t_m the fit's mid time (without a fit: the first sample;"
                       " fit nan)");
        double tMid = t_.front(), aMid = amplitude_.front();
        if (fit.valid)
        {
            tMid = 0.5*(fit.tStart + fit.tEnd);
            double sum = 0;
            std::size_t m = 0;
            for (std::size_t i = 0; i < t_.size(); ++i)
            {
                if (t_[i] >= fit.tStart && t_[i] <= fit.tEnd)
                {
                    sum += std::log(amplitude_[i]) - fit.rate*(t_[i] - tMid);
                    ++m;
                }
            }
            aMid = std::exp(sum/double(m));
        }
        const double omega = theoryRate();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t i = 0; i < t_.size(); ++i)
        {
            growth.row({t_[i], aMid*std::exp(omega*(t_[i] - tMid)),
                        fit.valid ? aMid*std::exp(fit.rate*(t_[i] - tMid)) : nan});
        }
        growth.close();
    }
};

const FunctionObject::Selection::Add<JetBreakup> addJetBreakup;

} // namespace functionObjects
} // namespace sph
