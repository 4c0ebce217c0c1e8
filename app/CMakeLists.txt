# The lab: vislab_core plus OpenGL (glad), GLFW and Dear ImGui, in layers: settings/ (no GL) <- model/ (no GL) <-
# gl/ and views/ <- shell/, panels/, widgets/ and cli/ (the executable).
add_subdirectory(settings)

# What the lab does without a window (simulation, 2D pipeline, undo, sessions, the volume pipeline), tested in
# tests/model.
file(GLOB VISLAB_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(vislab_lab_model STATIC ${VISLAB_MODEL_SOURCES})
target_link_libraries(vislab_lab_model PUBLIC vislab_settings vislab::core)

# The thin OpenGL layer and the views, as a library so tests/app can drive them without the window loop.
file(GLOB VISLAB_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/views/*.cpp)
add_library(vislab_gl STATIC ${VISLAB_GL_SOURCES})
target_include_directories(vislab_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vislab_gl PUBLIC vislab_lab_model vislab_settings vislab_video vislab::core vislab::glad vislab::stb glfw OpenGL::GL TBB::tbb)

# Video files (--record out.mp4): FFmpeg's libraries through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
add_library(vislab_video STATIC video/video_writer.cpp video/video_reader.cpp video/sound_file.cpp)
target_include_directories(vislab_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vislab_video PUBLIC vislab::core PRIVATE PkgConfig::LIBAV)

# The ShaderToy music played (ALSA, Debian's libasound2-dev).
find_package(Threads REQUIRED)
pkg_check_modules(ALSA REQUIRED IMPORTED_TARGET alsa)
add_library(vislab_audio STATIC audio/sound_player.cpp)
target_include_directories(vislab_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vislab_audio PUBLIC vislab::core PRIVATE PkgConfig::ALSA Threads::Threads)

# The scene of a headless render (cli/render_scene.h) and the volume options it reads with, GL-free: the executable
# and the Python module (python/) build on it.
set(VISLAB_CLI_SCENE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_scene.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/volume_args.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress_line.cpp)
add_library(vislab_cli_scene STATIC ${VISLAB_CLI_SCENE_SOURCES})
target_include_directories(vislab_cli_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vislab_cli_scene PUBLIC vislab_settings vislab::core CLI11::CLI11)

# What animate and render --backend gpu share with the Python module: the frames of an animation, the headless GPU
# ray caster and its hidden context.
set(VISLAB_CLI_FRAMES_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/animation_frames.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/cli/gpu_session.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/hidden_context.cpp)
add_library(vislab_cli_frames STATIC ${VISLAB_CLI_FRAMES_SOURCES})
target_compile_definitions(vislab_cli_frames PRIVATE VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vislab_cli_frames PUBLIC vislab_cli_scene vislab_gl vislab_video vislab_settings vislab::core)

file(GLOB VISLAB_APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shell/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.cpp)
list(REMOVE_ITEM VISLAB_APP_SOURCES ${VISLAB_CLI_SCENE_SOURCES} ${VISLAB_CLI_FRAMES_SOURCES})
add_executable(vislab ${VISLAB_APP_SOURCES})
target_compile_definitions(vislab PRIVATE VISLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vislab PRIVATE vislab_cli_frames vislab_cli_scene vislab_lab_model vislab_gl vislab_video vislab_audio vislab::imgui CLI11::CLI11
                                     nlohmann_json::nlohmann_json)
