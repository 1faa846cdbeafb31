# core/src/base: options and parameter declarations, text helpers, atomic files, summaries (Termination).
target_sources(oristudio_core PRIVATE
  atomic_file.cpp
  options.cpp
  params.cpp
  summary.cpp
  text.cpp
)
