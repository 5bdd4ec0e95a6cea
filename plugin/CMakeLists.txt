configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/flock2/version.hpp @ONLY)
# The git commit, refreshed at every build (rewritten only when it changes).
add_custom_target(flock2_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp
  COMMENT "" VERBATIM)

add_library(flock2
  src/flight/body_state.cpp
  src/flight/wing_profile.cpp
  src/flight/flight_model.cpp
  src/flight/attitude_controller.cpp
  src/flight/flight_step.cpp
  src/social/social_terms.cpp
  src/social/flock2_perception.cpp
  src/social/reynolds_perception.cpp
  src/social/target_integrator.cpp
  src/scene/scene.cpp
  src/scene/scene_loader.cpp
  src/scene/scene_toml.cpp
  src/scene/scene_checks.cpp
  src/scene/scene_writer.cpp
  src/scene/scene_schema.cpp
  src/scene/scene_world.cpp
  src/analysis/flock_metrics.cpp
  src/analysis/energy.cpp
  src/analysis/spectrum.cpp
  src/analysis/line_fit.cpp
  src/analysis/flock_clusters.cpp
  src/analysis/flock_border.cpp
  src/analysis/flock_spacing.cpp
  src/analysis/flock_shape.cpp
  src/analysis/flock_order.cpp
  src/analysis/correlation.cpp
  src/analysis/flock_tracks.cpp
  src/analysis/turn_propagation.cpp
  src/analysis/kymograph.cpp
  src/analysis/field_observables.cpp
  src/analysis/field_reference.cpp
  src/io/csv_writer.cpp
  src/io/csv_reader.cpp
  src/io/h5md_writer.cpp
  src/io/h5md_reader.cpp
  src/run/scene_run.cpp
  src/run/checkpoint.cpp
  src/run/outputs/run_outputs.cpp
  src/run/outputs/series_row.cpp
  src/run/outputs/series_output.cpp
  src/run/outputs/predator_output.cpp
  src/run/outputs/trajectory_output.cpp
  src/run/outputs/observables_output.cpp
  src/run/outputs/energy_output.cpp
  src/run/outputs/spectrum_output.cpp
  src/run/outputs/frames_output.cpp
  src/run/outputs/final_state_output.cpp
  src/run/outputs/summary_output.cpp
  src/bullet/broadphase_neighbours.cpp
  src/bullet/tick_hook.cpp
  src/bullet/flock.cpp
  src/bullet/world_state.cpp
  src/bullet/parallel_world.cpp
  src/bullet/turn_demand_source.cpp
  src/bullet/demand_chain.cpp
  src/world/triangle_mesh.cpp
  src/world/obstacle_field.cpp
  src/world/obstacle_avoidance.cpp
  src/world/predator_escape.cpp
  src/world/hunter.cpp
  src/world/contact_counter.cpp
  src/render/image.cpp
  src/render/camera.cpp
  src/render/offscreen_context.cpp
  src/render/renderer.cpp
  src/render/body_meshes.cpp
  src/render/scene_renderer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp
)
add_dependencies(flock2 flock2_commit)
add_library(flock2::flock2 ALIAS flock2)
target_include_directories(flock2 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flock2 PUBLIC PkgConfig::BULLET Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::FFTW3 assimp::assimp PkgConfig::OSMESA
  PkgConfig::LIBPNG HDF5::HDF5)
target_compile_options(flock2 PRIVATE -Wall -Wextra -Wpedantic)
# The public headers use C++20 (std::span, designated initialisers): a usage requirement, so a
# consumer of the installed package gets it without setting a standard itself.
target_compile_features(flock2 PUBLIC cxx_std_20)
# The neighbour scan's comparisons vectorise only when the compiler may assume they do not
# trap; nothing here enables floating-point traps, and the results are unchanged.
set_source_files_properties(src/bullet/broadphase_neighbours.cpp PROPERTIES
  COMPILE_OPTIONS -fno-trapping-math)
# ParallelDynamicsWorld repeats the arithmetic of Bullet's solver for contact-free bodies; Debian's
# library does not fuse multiply-adds, so neither may this file (bit-identity with Bullet).
set_source_files_properties(src/bullet/parallel_world.cpp PROPERTIES
  COMPILE_OPTIONS -ffp-contract=off)
# Where the project's own meshes are (the default bird and predator meshes of [render]).
target_compile_definitions(flock2 PRIVATE FLOCK2_MESH_DIR="${PROJECT_SOURCE_DIR}/meshes")
set_target_properties(flock2 PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS flock2 EXPORT flock2Targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/flock2 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/flock2/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flock2)
