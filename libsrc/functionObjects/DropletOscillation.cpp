// dropletOscillation: the shape of a free droplet (the fluid particles) and
// its l = 2 oscillation about the x axis (post/droplet/DropletShape.hpp):
// per time the extents along x, y, z (largest minus smallest coordinate
// plus l0) and the deformation D = I_xx - (I_yy + I_zz)/2 of the second
// moments; at the end the period (from the extrema of D) and the amplitude
// decay rate against Rayleigh's 2 pi/omega, omega^2 = 8 gamma/(rho0 R^3),
// and Lamb's 5 nu/R^2, R being the radius of the ball of the particles'
// volume, (3 N l0^3/(4 pi))^(1/3). No entries of its own: rho0, nu and
// sigma come from constant/transportProperties. Writes, with t0 the first
// time it runs at,
//     postProcessing/<name>/<t0>/dropletOscillation.dat
//         Time extentX extentY extentZ deformation
// row by row with the theory in its header, and at the end once more,
// whole, with the measured period and decay rate added to the header
// (they need every time).

#include "functionObjects/FunctionObject.hpp"
#include "post/droplet/DropletShape.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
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

std::string sci(double v) { return formatScientific(v, 5); }

//- Where the period comes from (DropletShape.hpp).
std::string source(const Oscillation& o)
{
    const std::string n = std::to_string(o.extrema) + " extrema";
    return o.fitted ? "damped cosine fitted from t = " + sci(o.fitFrom) + " s, " + n
                    : "from " + n + " of D";
}

} // namespace

class DropletOscillation final : public FunctionObject
{
public:
    static constexpr const char* typeName = "dropletOscillation";

    DropletOscillation(const std::string& name, const Dictionary&, const Context& context)
    :
        FunctionObject(name, context),
        c_(readCaseConstants(caseDir())),
        sigma_(readSurfaceTension(caseDir(), "the droplet's theory"))
    {}

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const DropletShape s = dropletShape(cloud, c_.l0);
        particles_ = s.particles;
        t_.push_back(t.value);
        D_.push_back(s.deformation());
        extent_.push_back(s.extent);
        // The theory in the header needs the droplet's particle count.
        if (!dat_)
        {
            dat_.emplace(caseDir(), name(), context().startTime, "dropletOscillation.dat",
                         columns(), 8, PostProcessingFile::Writing::rowByRow);
            writeHeader(*dat_, nullptr);
        }
        dat_->row(row(t_.size() - 1));
        std::cout << name() << ": extent " << formatFixed(s.extent.x()/c_.l0, 2) << " x "
                  << formatFixed(s.extent.y()/c_.l0, 2) << " x "
                  << formatFixed(s.extent.z()/c_.l0, 2) << " l0, D = " << sci(D_.back())
                  << " m^2\n";
    }

    void end() override
    {
        // A solve may end before the first time it runs at.
        if (!dat_) return;
        dat_->close();

        // The swing an extremum needs: a tenth of the initial deformation,
        // or of half the largest excursion from it for a drop started round
        // with a velocity (axisymmetricStrain), whose initial D is the
        // ball's own.
        scalar reference = std::abs(D_.front());
        for (const scalar d : D_) reference = std::max(reference, 0.5*std::abs(d - D_.front()));
        const Oscillation o = analyseOscillation(t_, D_, minimumSwingFraction*reference);

        PostProcessingFile dat(caseDir(), name(), context().startTime, "dropletOscillation.dat",
                               columns());
        writeHeader(dat, &o);
        for (std::size_t i = 0; i < t_.size(); ++i) dat.row(row(i));
        dat.close();

        const scalar Tr = rayleighPeriod(sigma_, c_.rho0, radius());
        std::cout << theory() << "\n"
                  << "Rayleigh period     " << sci(Tr) << " s\n";
        if (o.valid())
        {
            std::cout << "Measured period     " << sci(o.period) << " s (error "
                      << formatFixed(100*(o.period/Tr - 1), 2) << " %, " << source(o) << ")\n"
                      << "Amplitude decay     " << sci(o.dampingRate)
                      << " 1/s (Lamb 5 nu/R^2 = " << sci(lambDampingRate(c_.nu, radius()))
                      << " 1/s)\n";
        }
        else
        {
            std::cout << "No oscillation: fewer than three extrema of D (swings of more than a"
                         " tenth of the initial deformation, or of half the largest excursion"
                         " from it) in the selected times\n";
        }
        std::cout << "\nwriting " << fs::relative(dat.path(), caseDir()).string() << "\n";
    }

private:
    CaseConstants c_;
    scalar sigma_;
    std::size_t particles_ = 0;
    std::vector<scalar> t_, D_;
    std::vector<Vector3> extent_;
    std::optional<PostProcessingFile> dat_;     // the table as it grows

    static std::vector<std::string> columns()
    {
        return {"Time", "extentX", "extentY", "extentZ", "deformation"};
    }

    std::vector<double> row(std::size_t i) const
    {
        return {t_[i], extent_[i].x(), extent_[i].y(), extent_[i].z(), D_[i]};
    }

    scalar radius() const
    {
        return std::cbrt(3*scalar(particles_)/(4*pi))*c_.l0;
    }

    std::string theory() const
    {
        std::ostringstream os;
        os << particles_ << " fluid particles, R = " << radius() << " m ("
           << formatFixed(radius()/c_.l0, 2) << " l0), rho0 = " << c_.rho0 << ", nu = "
           << c_.nu << ", sigma = " << sigma_;
        return os.str();
    }

    //- measured: the analysis of every time, or null while they come in.
    void writeHeader(PostProcessingFile& dat, const Oscillation* measured) const
    {
        const scalar R = radius();
        const scalar Tr = rayleighPeriod(sigma_, c_.rho0, R);
        dat.comment(theory());
        dat.comment("Rayleigh period " + sci(Tr) + " s; Lamb decay rate 5 nu/R^2 = "
                    + sci(lambDampingRate(c_.nu, R)) + " 1/s");
        if (measured && measured->valid())
        {
            const Oscillation& o = *measured;
            dat.comment("measured period " + sci(o.period) + " s (error "
                        + formatFixed(100*(o.period/Tr - 1), 2) + " %), decay rate "
                        + sci(o.dampingRate) + " 1/s, " + source(o));
        }
        dat.comment("extent: max - min + l0 [m]; deformation D = Ixx - (Iyy + Izz)/2 [m^2]");
    }
};

const FunctionObject::Selection::Add<DropletOscillation> addDropletOscillation;

} // namespace functionObjects
} // namespace sph
