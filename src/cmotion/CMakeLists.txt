configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/cmotion/version.h @ONLY)

# Layers, each depending only on those below it (docs/ARCHITECTURE.md,
# checked by scripts/check-layering.sh):
#   core -> io, contour -> puppet, match, manifold, render, segment, synth -> pipeline -> eval -> exe
cmotion_add_library(cmotion_core
  SOURCES core/error.cc core/progress.cc core/parallel.cc
  DEPS Eigen3::Eigen Threads::Threads)

cmotion_add_library(cmotion_io
  SOURCES io/atomic_output.cc io/image_io.cc io/frame_folder.cc io/video_io.cc io/frame_output.cc
          io/cropped_masks.cc
          io/h264_writer.cc io/output_mark.cc io/temporaries.cc
  DEPS cmotion_core opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio GIF::GIF
       PkgConfig::FFMPEG)

cmotion_add_library(cmotion_puppet
  SOURCES puppet/body.cc puppet/motion.cc puppet/puppet.cc puppet/sequence.cc
  DEPS cmotion_io nlohmann_json::nlohmann_json)

cmotion_add_library(cmotion_contour
  SOURCES contour/contour.cc
  DEPS cmotion_core opencv_core opencv_imgproc)

cmotion_add_library(cmotion_match
  SOURCES match/shape_context.cc match/assignment.cc match/tps.cc match/correspondence.cc
          match/order_correction.cc match/cycle_alignment.cc match/alignment_costs.cc
          match/crossed_limbs.cc
          match/shape_distance.cc match/trajectories.cc
  DEPS cmotion_contour)

cmotion_add_library(cmotion_manifold
  SOURCES manifold/pca.cc manifold/olpp.cc manifold/isomap_lle.cc manifold/contour_manifold.cc
  DEPS cmotion_core)

# CGAL is confined to this one target and one translation unit.
cmotion_add_library(cmotion_mesh_cgal
  SOURCES render/triangulate_cgal.cc render/mesh.cc
  DEPS cmotion_contour)
target_link_libraries(cmotion_mesh_cgal PRIVATE CGAL::CGAL)
# GCC reports -Wnull-dereference false positives inside CGAL's and Boost's
# containers as they are instantiated here.
set_source_files_properties(render/triangulate_cgal.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

cmotion_add_library(cmotion_render
  SOURCES render/arap.cc render/texture.cc render/fill.cc
  DEPS cmotion_mesh_cgal opencv_core opencv_imgproc opencv_photo)

cmotion_add_library(cmotion_segment
  SOURCES segment/silhouettes.cc segment/vibe.cc segment/tracks.cc segment/photo_person.cc
  DEPS cmotion_core opencv_core opencv_imgproc opencv_video opencv_objdetect)

cmotion_add_library(cmotion_synth
  SOURCES synth/shape_synthesis.cc
  DEPS cmotion_core cmotion_contour)

cmotion_add_library(cmotion_pipeline
  SOURCES pipeline/animate.cc pipeline/carve.cc pipeline/perspective.cc
          pipeline/repair_clip.cc pipeline/video_person.cc pipeline/self_check.cc
          pipeline/interior_motion.cc
          pipeline/repair/method.cc pipeline/repair/frame_ranges.cc pipeline/repair/options.cc
          pipeline/repair/layers.cc pipeline/repair/reference.cc pipeline/repair/end_distances.cc
          pipeline/repair/span_search.cc pipeline/repair/blend.cc pipeline/repair/composite.cc
          pipeline/repair/synthesis.cc pipeline/repair/paper.cc pipeline/repair/hold.cc
          pipeline/repair/linear.cc pipeline/repair/flow.cc pipeline/repair/xu2008.cc
          pipeline/repair/ding2007.cc pipeline/repair/templates.cc pipeline/repair/repair_gap.cc
          pipeline/repair/own_motion.cc pipeline/repair/clip_source.cc
          pipeline/repair/clip_options.cc pipeline/repair/report.cc
          pipeline/repair/person_masks.cc pipeline/repair/find_missing.cc
          pipeline/repair/gap_frames.cc pipeline/repair/clip_gaps.cc
          pipeline/repair/damaged_frame.cc pipeline/repair/clip_writer.cc
          pipeline/animate/options.cc pipeline/animate/photo.cc pipeline/animate/reference.cc
          pipeline/animate/start.cc pipeline/animate/chain.cc pipeline/animate/timing.cc
          pipeline/animate/synthesis.cc pipeline/animate/canvas.cc pipeline/animate/mesh.cc
          pipeline/animate/texture.cc pipeline/animate/carving.cc pipeline/animate/holes.cc
          pipeline/animate/composite.cc pipeline/animate/check.cc pipeline/animate/frame.cc
          pipeline/animate/sink.cc pipeline/animate/report.cc
  DEPS cmotion_io cmotion_render cmotion_match cmotion_manifold cmotion_synth cmotion_segment
       opencv_photo opencv_video nlohmann_json::nlohmann_json)

cmotion_add_library(cmotion_eval
  SOURCES eval/metrics.cc eval/part_scores.cc eval/correspondence_truth.cc eval/correspondence_study.cc eval/noise.cc
          eval/manifold_study.cc eval/synthesis_study.cc eval/repair_study.cc
          eval/segmentation_study.cc eval/photo_person_study.cc eval/speed_table.cc
  DEPS cmotion_io cmotion_contour cmotion_match cmotion_manifold cmotion_puppet cmotion_synth
       cmotion_pipeline cmotion_segment)

add_executable(cmotion
  exe/cmotion.cc exe/cli_util.cc exe/synth_command.cc exe/eval_command.cc
  exe/measure_command.cc exe/correspond_command.cc exe/bench_command.cc
  exe/manifold_command.cc exe/animate_command.cc exe/silhouettes_command.cc
  exe/measure_repair_command.cc exe/repair_command.cc exe/repair_flags.cc
  exe/reference_input.cc exe/measure_segmentation_command.cc
  exe/measure_photo_command.cc exe/measure_fill_command.cc exe/part_table.cc
  exe/animate_flags.cc)
target_include_directories(cmotion PRIVATE ${PROJECT_BINARY_DIR}/generated)
# opencv_xphoto: `measure fill` compares OpenCV contrib's FSR inpainting.
target_link_libraries(cmotion PRIVATE opencv_xphoto cmotion_puppet cmotion_eval cmotion_match cmotion_manifold
  cmotion_render cmotion_pipeline cmotion_segment CLI11::CLI11
  nlohmann_json::nlohmann_json cmotion_build_flags)

if(CMOTION_BUILD_BENCHMARKS)
  # The benchmarks are linked whole into the binary so `cmotion bench` finds
  # their static registrations.
  add_library(cmotion_bench OBJECT ${PROJECT_SOURCE_DIR}/bench/correspondence_bench.cc
    ${PROJECT_SOURCE_DIR}/bench/manifold_bench.cc ${PROJECT_SOURCE_DIR}/bench/render_bench.cc
    ${PROJECT_SOURCE_DIR}/bench/segment_bench.cc)
  target_link_libraries(cmotion_bench PRIVATE cmotion_match cmotion_puppet cmotion_manifold
    cmotion_eval cmotion_render cmotion_segment benchmark::benchmark
    cmotion_build_flags)
  target_include_directories(cmotion_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_sources(cmotion PRIVATE $<TARGET_OBJECTS:cmotion_bench>)
  target_link_libraries(cmotion PRIVATE benchmark::benchmark)
  target_compile_definitions(cmotion PRIVATE CMOTION_HAVE_BENCHMARKS)
endif()
