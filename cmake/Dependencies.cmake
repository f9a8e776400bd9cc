# Every external dependency of cmotion, found once. Debian package names are in
# scripts/install-deps.sh.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video photo objdetect xphoto)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
# FFmpeg's libraries, for H.264 .mp4 output at a chosen x264 preset.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

if(CMOTION_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CMOTION_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
