# rcmsim_render: OSMesa off-screen frames, overlays, ffmpeg video (figures: rcmsim_plot)

# OSMesa is loaded at run time (dlopen in gl_context.cpp), so only its header is needed here;
# lodepng is linked by path, so that the exported static rcmsim::render links in a consumer
# project without extra find modules
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)

rcmsim_library(NAME render
  SOURCES camera_spec.cpp gl_context.cpp live_figure.cpp overlay_state.cpp
          png_writer.cpp scene_decor.cpp scene_drawer.cpp scene_renderer.cpp snapshot.cpp
          video_config.cpp video_encoder.cpp video_recorder.cpp
  PUBLIC_LIBS mujoco::mujoco Eigen3::Eigen
  PRIVATE_LIBS ${LODEPNG_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(rcmsim_render PRIVATE ${LODEPNG_INCLUDE_DIR})
