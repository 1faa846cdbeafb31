# studio/common: what every part of the studio shares: the log, interrupts, finite numbers, CSV text, the output folder life cycle, seeded sampling, import reports.
target_sources(oristudio_studio PRIVATE
  csv.cpp
  finite.cpp
  interrupt.cpp
  log.cpp
  output_folder.cpp
  pattern_report.cpp
  sampling.cpp
)
