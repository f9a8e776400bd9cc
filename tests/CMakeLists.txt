include(GoogleTest)

# Unit tests live beside the code (src/cmotion/<module>/*_test.cc).
set(CMOTION_TEST_SOURCES
  ${PROJECT_SOURCE_DIR}/src/cmotion/core/check_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/core/fast_log_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/core/parallel_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/atomic_output_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/output_mark_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/temporaries_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/image_io_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/frame_folder_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/io/video_io_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/puppet/puppet_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/eval/metrics_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/eval/part_scores_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/eval/correspondence_study_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/contour/contour_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/shape_context_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/assignment_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/crossed_limbs_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/tps_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/correspondence_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/shape_distance_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/match/trajectories_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/manifold/olpp_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/manifold/isomap_lle_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/manifold/contour_manifold_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/synth/shape_synthesis_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/segment/silhouettes_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/segment/tracks_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/segment/vibe_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/segment/photo_person_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/render/render_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/animate_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/animate/timing_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/animate/report_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/carve_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/interior_motion_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/perspective_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/self_check_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/repair_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/repair/report_test.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/pipeline/repair/find_missing_test.cc
)
add_executable(cmotion_tests ${CMOTION_TEST_SOURCES})
target_link_libraries(cmotion_tests PRIVATE cmotion_puppet cmotion_eval cmotion_match cmotion_manifold cmotion_render
  cmotion_synth cmotion_pipeline cmotion_segment
  GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json cmotion_build_flags)
gtest_discover_tests(cmotion_tests DISCOVERY_TIMEOUT 120)

# End-to-end tests of the binary: exit codes, one-line errors, no partial output.
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:cmotion>)
# (Under ASan and UBSan, beside the other tests, it takes 6-10 minutes.)
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 1500)
# Every repair method x reference kind x clip kind, animate's reference kinds x
# output kinds: each exits 0 with every frame (tiny clips; run under the
# sanitizers too).
add_test(NAME cli_matrix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_matrix_test.sh $<TARGET_FILE:cmotion>)
set_tests_properties(cli_matrix PROPERTIES TIMEOUT 900)
# A user's files safe: no video or photo replaced that cmotion did not write,
# no input written over, no temporary left after a kill or a Ctrl-C, photos
# refused as masks and words as numbers.
add_test(NAME cli_safety
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_safety_test.sh $<TARGET_FILE:cmotion>)
set_tests_properties(cli_safety PROPERTIES TIMEOUT 900)
# The README's tour and tutorial, run as they are written.
add_test(NAME readme_tour
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh $<TARGET_FILE:cmotion>
          ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_tour PROPERTIES TIMEOUT 600)
# The includes follow docs/ARCHITECTURE.md's order of the layers.
add_test(NAME layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})

# The Python module's tests (src/pycmotion/*_test.py) and its examples,
# with the interpreter it was built for.
if(CMOTION_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "cmotion: the Python tests need python3-pytest (scripts/install-deps.sh)")
  else()
    set(cmotion_pytest ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider)
    set(cmotion_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
        "CMOTION_BIN=$<TARGET_FILE:cmotion>")
    add_test(NAME python_module COMMAND ${cmotion_pytest} ${PROJECT_SOURCE_DIR}/src/pycmotion)
    add_test(NAME python_examples COMMAND ${cmotion_pytest} ${PROJECT_SOURCE_DIR}/examples)
    set_tests_properties(python_module python_examples PROPERTIES
      ENVIRONMENT "${cmotion_python_env}" TIMEOUT 900)
  endif()
endif()
