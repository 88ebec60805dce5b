/*---------------------------------------------------------------------------*\
Application
    vtkExport

Description
    postProcess -func vtkExport: the particle cloud of each selected time
    as VTK files for ParaView, like OpenFOAM's foamToVTK:
    VTK/<case>_<index>.vtp per time and the series VTK/<case>.pvd. What it
    writes and its entries: libsrc/functionObjects/VtkExport.cpp and
    libsrc/vtkIO/CaseVtkExport.hpp.

Usage
    \verbatim
    vtkExport [-case DIR] [-time RANGES | -latestTime] [-noZero]
              [-cloud particles] [-fields '(U rho)']
              [-periodicCopies | -fillAngle DEG] [-ascii]
    \endverbatim
    Entries from controlDict's functions { vtkExport { ... } } or from
    system/vtkExportDict; the options set the entries fields,
    periodicCopies, fillAngle and format ascii.
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "functionObjects/postProcess.hpp"

#include <charconv>
#include <sstream>

namespace po = boost::program_options;

namespace
{

//- "(U rho)" from "(U rho)", "U rho" or "U,rho".
std::string fieldList(const std::string& text)
{
    std::string words = text;
    for (char& c : words)
    {
        if (c == '(' || c == ')' || c == ',') c = ' ';
    }
    std::istringstream in(words);
    std::string list;
    for (std::string name; in >> name; ) list += (list.empty() ? "" : " ") + name;
    if (list.empty())
    {
        throw sph::Error("-fields: expected a list of field names such as"
                         " '(U rho)', found '" + text + "'");
    }
    return "(" + list + ")";
}

} // namespace

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "vtkExport",
        "Write the particle cloud of selected times as VTK files"
        " (VTK/<case>_<index>.vtp and VTK/<case>.pvd) for ParaView.",
        [](sph::Application& app)
        {
            app.options().add_options()
                ("fields", po::value<std::string>()->value_name("LIST"),
                    "fields to export, e.g. '(U rho)' (default: all)")
                ("periodicCopies",
                    "add the periodic copies that fill the full circle"
                    " (constant/sphProperties: periodic, transformType rotational)")
                ("fillAngle", po::value<double>()->value_name("DEG"),
                    "add the periodic copies that fill this angle (implies -periodicCopies)")
                ("ascii", "write uncompressed ascii .vtp files (for debugging)");
        },
        [](const sph::Application& app, sph::Dictionary& dict)
        {
            if (app.found("fields"))
            {
                dict.add("fields", fieldList(app.args()["fields"].as<std::string>()));
            }
            if (app.found("periodicCopies")) dict.add("periodicCopies", "yes");
            if (app.found("fillAngle"))
            {
                const double angle = app.args()["fillAngle"].as<double>();
                char text[32];
                const std::string value(text, std::to_chars(text, text + sizeof(text), angle).ptr);
                if (!(angle > 0 && angle <= 360))
                {
                    throw sph::Error("-fillAngle: expected an angle in (0, 360] degrees, found "
                                     + value);
                }
                dict.add("fillAngle", value);
            }
            if (app.found("ascii")) dict.add("format", "ascii");
        });
}
