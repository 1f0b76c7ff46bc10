// H.264 encoding by piping raw RGB frames to an ffmpeg child process from a writer thread.
#pragma once

#include <memory>
#include <string>

namespace rcmsim::render {

/// Encoder settings; sizes in pixels, fps in frames per second of the output video.
struct EncoderSettings {
  int width{640};                  ///< px, even
  int height{480};                 ///< px, even
  double fps{30.0};                ///< frames/s, > 0
  int crf{28};                     ///< x264 constant rate factor, [0, 51]
  std::string preset{"veryfast"};  ///< x264 preset
  int ring_frames{4};              ///< preallocated frame buffers, >= 2
  std::string ffmpeg{"ffmpeg"};    ///< ffmpeg executable, looked up in PATH
};

/// Streams frames into an .mp4 file (H.264, yuv420p) through `ffmpeg -f rawvideo -i -`.
///
/// Frames are packed RGB, bottom row first (the order of mjr_readPixels); ffmpeg flips them.
/// The caller fills a preallocated ring buffer slot (acquireFrame) and hands it over
/// (commitFrame); a writer thread writes slots to ffmpeg's stdin, so the caller blocks only
/// when every slot is waiting to be written. ffmpeg runs in its own process group, so a
/// Ctrl-C aimed at the simulator does not kill it: when the simulator dies the pipe closes and
/// ffmpeg still finishes a playable file. finish() (also run by the destructor) drains the
/// ring, closes the pipe and waits for ffmpeg.
class VideoEncoder {
 public:
  /// Starts ffmpeg writing output_path; throws RenderError when settings are bad or ffmpeg
  /// cannot be started.
  VideoEncoder(const std::string& output_path, const EncoderSettings& settings);
  /// Finishes the video; errors are swallowed (call finish() to see them).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Returns a free frame buffer of width*height*3 bytes, blocking while the ring is full;
  /// throws RenderError when ffmpeg has failed or finish() was called.
  unsigned char* acquireFrame();
  /// Hands the acquired buffer to the writer thread, to appear `repeat` (>= 1) times.
  void commitFrame(int repeat = 1);
  /// Drains pending frames, closes ffmpeg's input and waits for it; idempotent. Throws
  /// RenderError when ffmpeg failed (message includes its exit status).
  void finish();

  /// Frames handed to ffmpeg so far (repeats counted).
  long framesWritten() const;
  /// Seconds the caller spent blocked in acquireFrame() waiting for a free slot.
  double blockedSeconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcmsim::render
