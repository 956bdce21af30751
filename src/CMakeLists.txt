# Pipeline stages, lowest first; each links only the stages below it that it uses.
vox_stage(core   DEPS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
vox_stage(audio  DEPS vox::core PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::FFMPEG PkgConfig::FFTW3)
# Eigen's FFT front end on FFTW instead of its built-in kissfft: the spectrum is the largest
# cost of `animate` (~3x faster here). PUBLIC, because Eigen::FFT sits in the audio scratch
# structs, so every user of those headers must see the same backend.
target_compile_definitions(vox_audio_objects PUBLIC EIGEN_FFTW_DEFAULT)
vox_stage(video  DEPS vox::core PkgConfig::FFMPEG ${OpenCV_LIBS})
vox_stage(track  DEPS vox::core vox::video vox::face ${OpenCV_LIBS} dlib::dlib)
vox_stage(hmm    DEPS vox::core Boost::headers)
vox_stage(face   DEPS vox::core)
vox_stage(synth  DEPS vox::core vox::hmm)
vox_stage(model  DEPS vox::core vox::hmm vox::face vox::audio)
# The 3D head (TR-98-20 §2.4's "textured low-poly 3D head"): MediaPipe's canonical face mesh
# fitted to the model's reference face and driven by its points, and its glTF file. Eigen only,
# so the runtime library can write glTF without OpenCV.
vox_stage(head   DEPS vox::core vox::face)
set(VOX_CANONICAL_FACE_FILE ${PROJECT_SOURCE_DIR}/assets/mediapipe-canonical-face/canonical_face_model.obj)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/head/canonical_face.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_CANONICAL_FACE_FILE="${VOX_CANONICAL_FACE_FILE}"
  OBJECT_DEPENDS ${VOX_CANONICAL_FACE_FILE})
vox_stage(render DEPS vox::core vox::audio vox::video vox::head ${OpenCV_LIBS} PkgConfig::FFMPEG)
# Controls other tools read (ARKit blendshapes, visemes, action units, Rhubarb mouth cues) from
# a face's points; below the runtime, whose motion files carry them.
vox_stage(controls DEPS vox::core vox::hmm vox::face vox::model)
vox_stage(runtime DEPS vox::core vox::audio vox::hmm vox::face vox::synth vox::model vox::controls)
# The browser player's page (src/web/player_template.cpp embeds it): rebuilt when the page changes.
vox_stage(web    DEPS vox::core)
set(VOX_PLAYER_TEMPLATE_FILE ${PROJECT_SOURCE_DIR}/src/web/player_template.html)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/web/player_template.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_PLAYER_TEMPLATE_FILE="${VOX_PLAYER_TEMPLATE_FILE}"
  OBJECT_DEPENDS ${VOX_PLAYER_TEMPLATE_FILE})
vox_stage(eval   DEPS vox::core vox::hmm vox::synth vox::render)
vox_stage(pipeline DEPS vox::core vox::audio vox::video vox::track vox::hmm vox::face vox::synth vox::model vox::controls vox::runtime vox::render vox::eval)

# The trajectory solver's per-frame kernels, built a second time for AVX2 + FMA and chosen at
# run time (src/synth/block_frame_kernels.h): about 2x at D = 20 where the CPU has them.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/synth/block_frame_kernels_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast"
               COMPILE_DEFINITIONS VOX_HAVE_AVX2_KERNELS)
endif()

# The public API (include/voxface/, src/api/): libvoxface, a shared library built from the
# runtime stages' objects — model loading, audio decoding and features, the vocal HMM, eq. 3 and
# the motion exporters. It links neither the tracker nor video decoding nor OpenCV.
file(GLOB api_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/api/*.cpp)
add_library(voxface_runtime SHARED ${api_srcs})
set_target_properties(voxface_runtime PROPERTIES
  OUTPUT_NAME voxface VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(voxface_runtime
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(voxface_runtime PRIVATE VOXFACE_BUILDING)
target_link_libraries(voxface_runtime PRIVATE vox_core_objects vox_audio_objects vox_hmm_objects
  vox_face_objects vox_synth_objects vox_model_objects vox_controls_objects vox_runtime_objects vox_web_objects
  vox_head_objects)
# The default model is embedded (src/api/default_model.cpp): rebuilt when the file changes.
set(VOX_DEFAULT_MODEL_FILE ${PROJECT_SOURCE_DIR}/models/default.vxf)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/api/default_model.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_DEFAULT_MODEL_FILE="${VOX_DEFAULT_MODEL_FILE}"
  OBJECT_DEPENDS ${VOX_DEFAULT_MODEL_FILE})
add_library(voxface::voxface ALIAS voxface_runtime)

# The training library, libvoxface_train: the public training API (include/voxface/train.hpp)
# over clips, tracking, video, rendering, training and evaluation, above libvoxface. It adds the
# MP4 exporter to the registry when loaded. libvoxface exports only its public API, so this
# library holds its own copy of the runtime stages' objects it uses (core/log.h: why the log's
# state is still one per process).
file(GLOB api_train_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/api_train/*.cpp)
add_library(voxface_train SHARED ${api_train_srcs})
set_target_properties(voxface_train PROPERTIES
  OUTPUT_NAME voxface_train VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(voxface_train
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(voxface_train PRIVATE VOXFACE_BUILDING)
target_link_libraries(voxface_train PUBLIC voxface_runtime
  PRIVATE vox_core_objects vox_audio_objects vox_hmm_objects vox_face_objects vox_synth_objects
          vox_model_objects vox_controls_objects vox_runtime_objects vox_web_objects vox_head_objects
          vox_video_objects vox_track_objects vox_render_objects vox_eval_objects vox_pipeline_objects)
add_library(voxface::train ALIAS voxface_train)
