#include "post/io/PostProcessingFile.hpp"

#include <cstdio>

#include "core/error/error.hpp"

#include <algorithm>
#include <iomanip>
#include <system_error>
#include <utility>

namespace sph
{

PostProcessingFile::PostProcessingFile
(
    const std::filesystem::path& caseDir,
    const std::string& tool,
    const std::string& startTime,
    const std::string& fileName,
    std::vector<std::string> columns,
    int precision,
    Writing writing
)
:
    path_(caseDir/"postProcessing"/tool/startTime/fileName),
    tmp_(writing == Writing::whole ? path_.parent_path()/("." + fileName + ".writing") : path_),
    columns_(std::move(columns)),
    precision_(precision),
    // Room for the sign, "d.", the digits and "e-308", and for the names.
    width_(precision + 8),
    writing_(writing)
{
    for (const std::string& c : columns_)
    {
        width_ = std::max(width_, int(c.size()) + 2);
    }
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    if (writing_ == Writing::rowByRow && std::filesystem::exists(path_))
    {
        // A series of an earlier run (the solve's dense rows, say) is kept:
        // the new one goes beside it, as OpenFOAM's tables do.
        const std::filesystem::path stem = path_.stem(), ext = path_.extension();
        for (int k = 1; std::filesystem::exists(path_); ++k)
        {
            path_ = path_.parent_path()/(stem.string() + "_" + std::to_string(k) + ext.string());
        }
        tmp_ = path_;
    }
    os_.open(tmp_, std::ios::trunc);
    if (!os_)
    {
        throw Error("cannot write " + path_.string());
    }
    os_ << std::setprecision(precision_);
}

PostProcessingFile::~PostProcessingFile()
{
    if (closed_) return;
    if (writing_ == Writing::rowByRow)
    {
        os_.close();
        return;
    }
    // A table abandoned by an error is removed, not left half-written.
    os_.close();
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
}

void PostProcessingFile::comment(const std::string& text)
{
    if (headerWritten_)
    {
        throw Error(path_.string() + ": comment after the first row");
    }
    os_ << "# " << text << '\n';
}

void PostProcessingFile::writeHeader()
{
    os_ << '#';
    for (std::size_t c = 0; c < columns_.size(); ++c)
    {
        os_ << std::setw(c == 0 ? width_ - 1 : width_) << columns_[c];
    }
    os_ << '\n';
    headerWritten_ = true;
}

void PostProcessingFile::row(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
    {
        throw Error(path_.string() + ": a row of " + std::to_string(values.size())
                  + " values for " + std::to_string(columns_.size()) + " columns");
    }
    if (!headerWritten_) writeHeader();
    for (const double v : values)
    {
        os_ << std::setw(width_) << v;
    }
    os_ << '\n';
    if (writing_ == Writing::rowByRow)
    {
        os_.flush();
        if (!os_) throw Error("cannot write " + path_.string());
    }
}

void PostProcessingFile::close()
{
    if (closed_) return;
    if (!headerWritten_) writeHeader();
    os_.close();
    if (!os_)
    {
        throw Error("cannot write " + path_.string());
    }
    if (writing_ == Writing::rowByRow)
    {
        closed_ = true;
        return;
    }
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec)
    {
        throw Error("cannot rename " + tmp_.string() + " to " + path_.string()
                  + ": " + ec.message());
    }
    closed_ = true;
}

std::string formatFixed(double v, int digits)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
    return buf;
}


std::string formatScientific(double v, int digits)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*e", digits, v);
    return buf;
}

} // namespace sph
