configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/cmotion/version.h @ONLY)

# Layers, each depending only on those below it:
#   core -> io -> puppet, eval -> exe
cmotion_add_library(cmotion_core
  SOURCES core/error.cc core/progress.cc
  DEPS Eigen3::Eigen)

cmotion_add_library(cmotion_io
  SOURCES io/atomic_output.cc io/image_io.cc io/frame_folder.cc io/video_io.cc
  DEPS cmotion_core opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio GIF::GIF)

cmotion_add_library(cmotion_puppet
  SOURCES puppet/body.cc puppet/motion.cc puppet/puppet.cc puppet/sequence.cc
  DEPS cmotion_io nlohmann_json::nlohmann_json)

cmotion_add_library(cmotion_eval
  SOURCES eval/metrics.cc
  DEPS cmotion_io)

add_executable(cmotion
  exe/cmotion.cc exe/cli_util.cc exe/synth_command.cc exe/eval_command.cc)
target_include_directories(cmotion PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(cmotion PRIVATE cmotion_puppet cmotion_eval CLI11::CLI11
  nlohmann_json::nlohmann_json cmotion_build_flags)
