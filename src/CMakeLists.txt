# Pipeline stages, lowest first (the floors: docs/DEVELOPING.md; scripts/check-layering checks
# that each includes only itself and the stages it lists, lists only what it includes, and
# lists only stages above which it is declared). RUNTIME: held by libvoxface.
vox_stage(core RUNTIME DEPS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
# FFmpeg's handles, error text, log routing and in-memory input, for every stage that calls
# FFmpeg (audio decoding, video decoding, the MP4 writers). Mostly header-only.
vox_stage(ffmpeg RUNTIME DEPS vox::core PkgConfig::FFMPEG)
# Speaker-independent phonetic evidence (issue 22): viseme-class posteriors from pocketsphinx's
# phone-loop lattice, an optional extra stream of the vocal HMM's features.
vox_stage(phonetic RUNTIME DEPS vox::core vox_pocketsphinx)
target_compile_definitions(vox_phonetic_objects PRIVATE VOX_POCKETSPHINX_MODELDIR="${VOX_POCKETSPHINX_MODELDIR}")
# Audio in: any file or buffer decoded, downmixed and resampled to the analysis rate.
vox_stage(audio RUNTIME DEPS vox::core vox::ffmpeg PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::FFMPEG)
# TR-98-20 §2.1's audio features (LPC, RASTA-PLP, prosody), frame-locked to the video.
vox_stage(features RUNTIME DEPS vox::core vox::audio vox::phonetic PkgConfig::FFTW3)
# Eigen's FFT front end on FFTW instead of its built-in kissfft: the spectrum is the largest
# cost of `animate` (~3x faster here). PUBLIC, because Eigen::FFT sits in the feature scratch
# structs, so every user of those headers must see the same backend.
target_compile_definitions(vox_features_objects PUBLIC EIGEN_FFTW_DEFAULT)
vox_stage(hmm RUNTIME DEPS vox::core Boost::headers)
vox_stage(face RUNTIME DEPS vox::core)
vox_stage(synth RUNTIME DEPS vox::core vox::hmm)
vox_stage(model RUNTIME DEPS vox::core vox::phonetic vox::hmm vox::face)
# The 3D head (TR-98-20 §2.4's "textured low-poly 3D head"): MediaPipe's canonical face mesh
# fitted to the model's reference face and driven by its points, and its glTF file. Eigen only,
# so the runtime library can write glTF without OpenCV.
vox_stage(head RUNTIME DEPS vox::core vox::face)
set(VOX_CANONICAL_FACE_FILE ${PROJECT_SOURCE_DIR}/assets/mediapipe-canonical-face/canonical_face_model.obj)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/head/canonical_face.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_CANONICAL_FACE_FILE="${VOX_CANONICAL_FACE_FILE}"
  OBJECT_DEPENDS ${VOX_CANONICAL_FACE_FILE})
# Controls other tools read (ARKit blendshapes, visemes, action units, Rhubarb mouth cues) from
# a face's points; below export, whose motion JSON and controls files carry them.
vox_stage(controls RUNTIME DEPS vox::core vox::face vox::model)
vox_stage(runtime RUNTIME DEPS vox::core vox::audio vox::phonetic vox::features vox::hmm vox::synth vox::model)
# Every output behind one interface (export/format.h) and one registry: motion JSON/CSV, the
# controls, Rhubarb's cue files, the browser player, the 3D head as glTF (the MP4 previews are
# preview/'s, registered by libvoxface_train). The player's page (export/player_template.cpp
# embeds it) is rebuilt when the page changes.
vox_stage(export RUNTIME DEPS vox::core vox::audio vox::model vox::head vox::controls vox::runtime)
set(VOX_PLAYER_TEMPLATE_FILE ${PROJECT_SOURCE_DIR}/src/export/player_template.html)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/export/player_template.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_PLAYER_TEMPLATE_FILE="${VOX_PLAYER_TEMPLATE_FILE}"
  OBJECT_DEPENDS ${VOX_PLAYER_TEMPLATE_FILE})
# The training side (libvoxface_train): video decoding, tracking, rendering, evaluation, training.
vox_stage(video DEPS vox::core vox::ffmpeg PkgConfig::FFMPEG ${VOX_OPENCV_LIBS} PkgConfig::LIBPNG)
vox_stage(track DEPS vox::core vox::video vox::face ${VOX_OPENCV_LIBS} opencv_objdetect dlib::dlib)
vox_stage(render DEPS vox::core vox::ffmpeg vox::video vox::head ${VOX_OPENCV_LIBS} PkgConfig::FFMPEG)
# The metrics and the figure-eight experiment's numbers: no OpenCV (its plot is a preview).
vox_stage(eval DEPS vox::core vox::hmm vox::synth)
# Training audio perturbations (issue 22): copies of a clip's sound as other voices, channels,
# codecs and rooms give it, through FFmpeg's filters and codecs; the face track is kept.
vox_stage(augment DEPS vox::core vox::ffmpeg PkgConfig::FFMPEG PkgConfig::AVFILTER PkgConfig::FFTW3)
target_compile_definitions(vox_augment_objects PRIVATE EIGEN_FFTW_DEFAULT)
# Clips, training and evaluation (TR-98-20 §2.2).
vox_stage(pipeline DEPS vox::core vox::audio vox::phonetic vox::features vox::augment vox::video vox::track vox::hmm vox::face vox::synth
  vox::model vox::controls vox::runtime vox::eval)
# Pictures for people: the MP4 previews (2D photo warp or 3D head) with their frames, the track
# overlay and the figure-eight plot (TR-98-20 Figure 4).
vox_stage(preview DEPS vox::core vox::audio vox::video vox::track vox::hmm vox::synth vox::model vox::head
  vox::runtime vox::export vox::render vox::eval)

# The trajectory solver's per-frame kernels, built a second time for AVX2 + FMA and chosen at
# run time (src/synth/block_frame_kernels.h): about 2x at D = 20 where the CPU has them.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/synth/block_frame_kernels_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast"
               COMPILE_DEFINITIONS VOX_HAVE_AVX2_KERNELS)
endif()

# The public API (include/voxface/, src/api/): libvoxface, a shared library built from the
# runtime stages' objects (those marked RUNTIME above) — model loading, audio decoding and
# features, the vocal HMM, eq. 3 and the motion exporters. It links neither the tracker nor video
# decoding nor OpenCV. What it exports is src/api/libvoxface.map: the public API (VOXFACE_0) and
# the runtime stages' vox:: internals (VOXFACE_PRIVATE) for libvoxface_train.
file(GLOB api_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/api/*.cpp)
add_library(voxface_runtime SHARED ${api_srcs})
set_target_properties(voxface_runtime PROPERTIES
  OUTPUT_NAME voxface VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/src/api/libvoxface.map)
target_include_directories(voxface_runtime
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(voxface_runtime PRIVATE VOXFACE_BUILDING)
# -Bsymbolic-functions: the library's own calls bind to its own functions at link time (direct
# calls, as when they were hidden); nothing outside is meant to interpose them.
target_link_options(voxface_runtime PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/src/api/libvoxface.map -Wl,-Bsymbolic-functions)
target_link_libraries(voxface_runtime PRIVATE vox_core_objects vox_ffmpeg_objects vox_audio_objects vox_features_objects vox_phonetic_objects vox_hmm_objects
  vox_face_objects vox_synth_objects vox_model_objects vox_controls_objects vox_runtime_objects vox_head_objects
  vox_export_objects)
# The default model is embedded (src/api/default_model.cpp): rebuilt when the file changes.
set(VOX_DEFAULT_MODEL_FILE ${PROJECT_SOURCE_DIR}/models/default.vxf)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/api/default_model.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_DEFAULT_MODEL_FILE="${VOX_DEFAULT_MODEL_FILE}"
  OBJECT_DEPENDS ${VOX_DEFAULT_MODEL_FILE})
add_library(voxface::voxface ALIAS voxface_runtime)

# A shared library of src/FOLDER/*.cpp above libvoxface, named NAME (libNAME.so.MAJOR), with the
# public headers: libvoxface_train and libvoxface_live.
function(vox_api_library name folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${folder}/*.cpp)
  add_library(${name} SHARED ${srcs})
  set_target_properties(${name} PROPERTIES
    OUTPUT_NAME ${name} VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
    # libvoxface beside it wherever both are copied (the pip package: setup.py), besides the
    # build tree's own folder that CMake adds.
    BUILD_RPATH "$ORIGIN")
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE VOXFACE_BUILDING)
  target_link_libraries(${name} PUBLIC voxface_runtime)
endfunction()

# The cluster library, libvoxface_cluster (include/voxface/cluster.hpp): the job's processes (the
# MPI world under mpirun or srun, or this process alone) and batch jobs on threads and ranks. The
# one library that links MPI (VOX_WITH_MPI), so libvoxface stays free of it.
vox_api_library(voxface_cluster api_cluster)
target_link_libraries(voxface_cluster PRIVATE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
if(VOX_WITH_MPI)
  target_compile_definitions(voxface_cluster PRIVATE VOX_WITH_MPI)
  target_link_libraries(voxface_cluster PRIVATE MPI::MPI_CXX)
endif()
add_library(voxface::cluster ALIAS voxface_cluster)

# The training library, libvoxface_train: the public training API (include/voxface/train.hpp)
# over clips, tracking, video, rendering, training and evaluation, above libvoxface. It adds the
# MP4 exporter to the registry when loaded. It holds the training stages' objects only and
# calls the runtime stages in libvoxface (src/api/internal.h): one copy of every function, one
# log and one temporaries registry per process.
vox_api_library(voxface_train api_train)
target_link_libraries(voxface_train
  PUBLIC voxface_cluster
  PRIVATE vox_video_objects vox_track_objects vox_render_objects vox_eval_objects vox_augment_objects vox_pipeline_objects
          vox_preview_objects)
add_library(voxface::train ALIAS voxface_train)

# The live library, libvoxface_live (include/voxface/live.hpp): audio as it arrives (raw PCM, a
# file paced in real time, a capture device), each final frame out as a JSON line or VMC OSC, and
# the local web server of the live page. Built on libvoxface's public API only (its sources
# include no stage), like the CLI; its packages (liblo, libavdevice, Beast) stay out of libvoxface.
# libavdevice is opened with dlopen when a capture device is named (audio_input.cpp says why):
# its headers, not its library.
vox_api_library(voxface_live api_live)
target_link_libraries(voxface_live
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json Boost::headers Threads::Threads PkgConfig::LIBLO
          PkgConfig::FFMPEG ${CMAKE_DL_LIBS})
target_include_directories(voxface_live PRIVATE ${AVDEVICE_INCLUDE_DIRS})
add_library(voxface::live ALIAS voxface_live)
# The live page's additions to the player page (src/api_live/live_page.cpp embeds them): rebuilt
# when the page changes.
set(VOX_LIVE_PAGE_FILE ${PROJECT_SOURCE_DIR}/src/api_live/live_page.html)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/api_live/live_page.cpp PROPERTIES
  COMPILE_DEFINITIONS VOX_LIVE_PAGE_FILE="${VOX_LIVE_PAGE_FILE}"
  OBJECT_DEPENDS ${VOX_LIVE_PAGE_FILE})
# Every symbol either library uses is defined in it or in a library it links: a runtime
# function libvoxface stopped exporting fails here, at link time, not when a user loads it.
# (Not under the sanitizers, whose runtimes a shared library leaves to the executable.)
if(NOT VOX_SANITIZE AND NOT VOX_FUZZ)
  target_link_options(voxface_runtime PRIVATE -Wl,--no-undefined)
  target_link_options(voxface_train PRIVATE -Wl,--no-undefined)
  target_link_options(voxface_live PRIVATE -Wl,--no-undefined)
  target_link_options(voxface_cluster PRIVATE -Wl,--no-undefined)
endif()
