# render: OpenCV chase renderer, video sink, figures (the recording format is record/).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

add_library(render STATIC
  box_plot.cpp
  camera.cpp
  chase_renderer.cpp
  chase_video.cpp
  figures.cpp
  overlay_draw.cpp
  python_script.cpp
  render_options.cpp
  road_background.cpp
  video_sink.cpp
)
add_library(standoff::render ALIAS render)
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(render PUBLIC common record sumo_net Eigen3::Eigen ${OpenCV_LIBS})
# figures.py ships in share/standoff/ (common/resources.h; override: STANDOFF_FIGURES_SCRIPT).
