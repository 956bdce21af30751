# Pipeline stages, lowest first; each links only the stages below it that it uses.
vox_stage(core   DEPS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
vox_stage(audio  DEPS vox::core PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::FFMPEG PkgConfig::FFTW3)
# Eigen's FFT front end on FFTW instead of its built-in kissfft: the spectrum is the largest
# cost of `animate` (~3x faster here). PUBLIC, because Eigen::FFT sits in the audio scratch
# structs, so every user of those headers must see the same backend.
target_compile_definitions(vox_audio PUBLIC EIGEN_FFTW_DEFAULT)
vox_stage(video  DEPS vox::core PkgConfig::FFMPEG ${OpenCV_LIBS})
vox_stage(track  DEPS vox::core vox::video ${OpenCV_LIBS} dlib::dlib)
vox_stage(hmm    DEPS vox::core Boost::headers)
vox_stage(face   DEPS vox::core)
vox_stage(synth  DEPS vox::core vox::hmm)
vox_stage(model  DEPS vox::core vox::hmm vox::face vox::audio)
vox_stage(render DEPS vox::core vox::audio vox::video ${OpenCV_LIBS} PkgConfig::FFMPEG)
vox_stage(runtime DEPS vox::core vox::audio vox::hmm vox::face vox::synth vox::model)
vox_stage(eval   DEPS vox::core vox::hmm vox::synth vox::render)
vox_stage(pipeline DEPS vox::core vox::audio vox::video vox::track vox::hmm vox::face vox::synth vox::model vox::runtime vox::render vox::eval)

# The trajectory solver's per-frame kernels, built a second time for AVX2 + FMA and chosen at
# run time (src/synth/block_frame_kernels.h): about 2x at D = 20 where the CPU has them.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/synth/block_frame_kernels_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast"
               COMPILE_DEFINITIONS VOX_HAVE_AVX2_KERNELS)
endif()
