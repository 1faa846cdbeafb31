# studio/outputs: the writers: CSV, summary.json, exports (FOLD, OBJ, STL), VTU/PVD, frames, plots, animations.
target_sources(oristudio_studio PRIVATE
  csv_writer.cpp
  export_mesh.cpp
  export_writer.cpp
  summary_json.cpp
  writers.cpp
)
# Backed by the render layer: compiled only with it.
if(TARGET oristudio_render)
  target_sources(oristudio_studio PRIVATE animation_writer.cpp frame_fields.cpp plot_writer.cpp render_writers.cpp)
endif()
