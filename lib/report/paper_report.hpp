#pragma once
// results/paper.md: every number of the paper's results (cases/<case>/paper.ini) beside ours (the
// runs' files, case_data.hpp), with the gap in percent, and the semi-empirical depth for each
// case's projectile. Nothing in it is typed in: the paper's numbers and words come from the
// paper.ini files, ours from the runs.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/case_data.hpp"

namespace cdem::report {

/// The cases in the roles the paper gives them (Sec. 4.1-4.4). Any may be absent: its rows are
/// left out.
struct PaperCases {
  std::optional<CaseData> plain;  ///< plain-1080
  std::optional<CaseData> frc1;   ///< frc1-1080
  std::optional<CaseData> frc3;   ///< frc3-1080
  std::optional<CaseData> frc2;   ///< frc2-970
  std::optional<CaseData> ens1;   ///< frc1-ens: ten 1 % samples (Table 4, Fig. 16-17)
  std::optional<CaseData> ens3;   ///< frc3-ens
  std::vector<CaseData> mesh_study;  ///< plain-1080 on finer meshes
};

struct Figure {
  std::string label;  ///< e.g. "Fig. 11: depth-time curves"
  std::string path;   ///< relative to the report
};

struct ReportOptions {
  std::string title = "Results against the paper";
  std::string note;              ///< a paragraph under the title (e.g. "smoke run")
  std::string command;           ///< how it was made (printed in the header)
  std::vector<Figure> figures;
  std::string report_dir;        ///< where the report goes: figures are checked relative to it
};

/// The whole Markdown text.
std::string render_paper_report(const PaperCases& cases, const ReportOptions& opt);

/// The headline rows of the report (README.md's results section): the depths, the main-crack
/// areas, Table 4's E~ and the R = 0.9 widths, paper beside ours with the gap, then the figures
/// with their paths prefixed by `link_prefix` (e.g. "results/").
std::string render_headline(const PaperCases& cases, const ReportOptions& opt,
                            const std::string& link_prefix);

inline const char* kReadmeBegin = "<!-- paper-results:begin (written by cdem-report --readme) -->";
inline const char* kReadmeEnd = "<!-- paper-results:end -->";

/// `text` with everything between the lines kReadmeBegin and kReadmeEnd replaced by `content`;
/// InputError (naming `path`) unless both markers are there, in that order.
std::string replace_marked_block(const std::string& text, const std::string& content,
                                 const std::string& path);

}  // namespace cdem::report
