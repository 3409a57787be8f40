// The analysis files written into a directory (arches/analysis_files.h).
#include "arches/analysis_files.h"

#include <filesystem>
#include <map>

#include "arches/analysis_report.h"
#include "arches/checkpoint.h"

namespace arches {

void write_figure_csvs(const std::string& dir, const std::vector<PointResult>& points) {
    std::filesystem::create_directories(dir);
    const std::map<std::string, std::string> files = figure_tables(points);
    write_files_atomically(dir, {files.begin(), files.end()});
}

void write_analysis(const std::string& dir, const std::vector<PointResult>& points) {
    std::filesystem::create_directories(dir);
    write_files_atomically(dir, analysis_files(points));
}

}  // namespace arches
