// cdem-report: results/paper.md, every number of the paper's results (cases/<case>/paper.ini)
// beside ours (the runs Makefile.cases made), with the gap in percent and the semi-empirical
// depth for each case's projectile. The logic is lib/report.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "crack/text_out.hpp"
#include "report/paper_report.hpp"

using namespace cdem;
using namespace cdem::report;

namespace {

const ToolInfo kInfo{
    "cdem-report",
    "the results table against the paper (Markdown): the paper's numbers from cases/<case>/paper.ini "
    "beside those of the runs in the runs folder, with the gap in percent",
    "cdem-report --plain plain-1080 --frc1 frc1-1080 --frc3 frc3-1080 --frc2 frc2-970 "
    "--ens1 frc1-ens --ens3 frc3-ens --mesh-study plain-1080-m2 --figure 'Fig. 11=figures/fig11.png' "
    "-o results/paper.md"};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app;
  setup_app(app, kInfo);
  std::string out_path, cases_dir = "cases", runs_dir = "out";
  std::string plain, frc1, frc3, frc2, ens1, ens3;
  std::vector<std::string> mesh_study, figures;
  ReportOptions opt;
  app.add_option("-o,--output", out_path, "Markdown file to write")->required();
  app.add_option("--cases", cases_dir, "Folder of the case folders (case.ini, paper.ini)")->capture_default_str();
  app.add_option("--runs", runs_dir, "Folder of the runs' outputs, one folder per case")->capture_default_str();
  app.add_option("--plain", plain, "Case of plain concrete (paper: plain-1080)");
  app.add_option("--frc1", frc1, "Case of 1 vol% FRC (frc1-1080)");
  app.add_option("--frc3", frc3, "Case of 3 vol% FRC (frc3-1080)");
  app.add_option("--frc2", frc2, "Case of the 2 vol% FRC cylinder (frc2-970)");
  app.add_option("--ens1", ens1, "Ensemble of 1 vol% samples (frc1-ens; case.ini: ensemble-seeds)");
  app.add_option("--ens3", ens3, "Ensemble of 3 vol% samples (frc3-ens)");
  app.add_option("--mesh-study", mesh_study, "A finer-mesh version of --plain (repeat for each)");
  app.add_option("--figure", figures, "A figure to link: 'LABEL=PATH', PATH relative to the output");
  app.add_option("--title", opt.title, "Title of the report")->capture_default_str();
  app.add_option("--note", opt.note, "A paragraph under the title");
  std::string readme;
  app.add_option("--readme", readme,
                 "Also put the headline rows between the paper-results markers of this file "
                 "(README.md), its links relative to it");

  return run_tool(app, kInfo, argc, argv, [&] {
    for (const auto& f : figures) {
      const std::size_t eq = f.find('=');
      require(eq != std::string::npos && eq > 0 && eq + 1 < f.size(),
              "--figure '" + f + "': expected LABEL=PATH");
      opt.figures.push_back({f.substr(0, eq), f.substr(eq + 1)});
    }
    require(!mesh_study.empty() ? !plain.empty() : true, "--mesh-study needs --plain");
    PaperCases pc;
    auto load = [&](const std::string& name, std::optional<CaseData>& into) {
      if (!name.empty()) into = load_case(cases_dir, runs_dir, name);
    };
    load(plain, pc.plain);
    load(frc1, pc.frc1);
    load(frc3, pc.frc3);
    load(frc2, pc.frc2);
    load(ens1, pc.ens1);
    load(ens3, pc.ens3);
    require(pc.plain || pc.frc1 || pc.frc3 || pc.frc2 || pc.ens1 || pc.ens3,
            "no case given (--plain, --frc1, --frc3, --frc2, --ens1, --ens3)");
    for (const auto& m : mesh_study) pc.mesh_study.push_back(load_case(cases_dir, runs_dir, m));
    opt.report_dir = std::filesystem::path(out_path).parent_path().string();
    opt.command = command_line();
    const std::string text = render_paper_report(pc, opt);

    // The report's folder (results/) may not exist yet in a fresh tree.
    if (!opt.report_dir.empty()) std::filesystem::create_directories(opt.report_dir);
    std::string readme_text;
    if (!readme.empty()) {
      std::ifstream in(readme);
      require(static_cast<bool>(in), readme + ": cannot open");
      std::stringstream ss;
      ss << in.rdbuf();
      // Links from the README's folder to the report's.
      namespace sfs = std::filesystem;
      auto dir_of = [](const std::string& p) {
        const sfs::path d = sfs::path(p).parent_path();
        return sfs::absolute(d.empty() ? sfs::path(".") : d);
      };
      std::string prefix = sfs::relative(dir_of(out_path), dir_of(readme)).generic_string();
      prefix = prefix == "." ? "" : prefix + "/";
      readme_text = replace_marked_block(ss.str(), render_headline(pc, opt, prefix), readme);
    }
    crack::TextFile out(out_path);
    out.out() << text;
    out.commit();
    if (!readme.empty()) {
      crack::TextFile r(readme);
      r.out() << readme_text;
      r.commit();
    }
    std::size_t runs = 0, n = 0;
    for (const auto* c : {&pc.plain, &pc.frc1, &pc.frc3, &pc.frc2, &pc.ens1, &pc.ens3})
      if (*c) ++n, runs += (*c)->samples.size();
    n += pc.mesh_study.size();
    runs += pc.mesh_study.size();
    std::cout << "wrote " << out_path << ": " << n << " cases, " << runs << " runs\n";
    return kExitOk;
  });
}
