# The results report (issue 6): the paper's numbers (cases/*/paper.ini) beside the runs' (HDF5 files
# and CSVs), the semi-empirical depth, radial-crack counts, the main-crack patches for Fig. 14.
target_sources(cdem PRIVATE
  ini.cpp
  forrestal.cpp
  resistance.cpp
  radial_cracks.cpp
  case_data.cpp
  markdown.cpp
  paper_report.cpp
  patches.cpp)
