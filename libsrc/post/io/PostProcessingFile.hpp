/*---------------------------------------------------------------------------*\
Description
    A table where OpenFOAM's post-processing puts it:
    <case>/postProcessing/<tool>/<startTime>/<file>, with '#' comment lines
    (the settings the values depend on) and a '#' header naming the
    columns, then one row of numbers per line, columns aligned, so that
    gnuplot, numpy.loadtxt and a spreadsheet all read it.

    A table of one time is written under a temporary name and renamed when
    closed, so a plot never reads half a table; a table that grows during
    a run (rowByRow: a function object's time series) is written in place,
    each row flushed, and kept whatever ends the run; it never replaces an
    existing table: a second series of the same folder goes to
    <file>_1.dat, <file>_2.dat, ...

Usage
    \verbatim
    sph::PostProcessingFile dat(caseDir, "surgeFront", "0", "surgeFront.dat",
                                {"Time", "xFront", "T", "Z"});
    dat.comment("a = 0.05715 m");        // before the first row
    dat.row({t, x, T, Z});
    dat.close();                         // or the destructor
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sph
{

class PostProcessingFile
{
public:
    enum class Writing { whole, rowByRow };

    PostProcessingFile(const std::filesystem::path& caseDir, const std::string& tool,
                       const std::string& startTime, const std::string& fileName,
                       std::vector<std::string> columns, int precision = 8,
                       Writing writing = Writing::whole);
    ~PostProcessingFile();

    PostProcessingFile(const PostProcessingFile&) = delete;
    PostProcessingFile& operator=(const PostProcessingFile&) = delete;

    //- A '#' line above the column header. Throws sph::Error after a row.
    void comment(const std::string& text);

    //- One row; throws sph::Error if the count differs from the columns'.
    void row(const std::vector<double>& values);

    //- Finish and rename into place. Throws sph::Error on a write failure.
    void close();

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::filesystem::path tmp_;
    std::ofstream os_;
    std::vector<std::string> columns_;
    int precision_;
    int width_;
    Writing writing_;
    bool headerWritten_ = false;
    bool closed_ = false;

    void writeHeader();
};

//- v with `digits` decimals, for the utilities' summary tables.
std::string formatFixed(double v, int digits);

//- v in scientific notation with `digits` decimals.
std::string formatScientific(double v, int digits);

} // namespace sph
