// SPDX-License-Identifier: MIT
#include "render/video_encoder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>

#if defined(__x86_64__)
#include <cpuid.h>
#endif

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace ovaldem::render {

namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + av_error(code));
}

// FFmpeg's objects, each freed by its own call.
struct FreeFormat {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct FreeCodec {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FreePacket {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FreeFrame {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct FreeScaler {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
using FormatInput = std::unique_ptr<AVFormatContext, FreeFormat>;

// A file opened for reading its container (`what`: the error's words);
// with `probe`, its streams' parameters read too.
FormatInput open_input(const std::string& path, const std::string& what, bool probe) {
  AVFormatContext* fmt = nullptr;
  check(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr), what + " " + path);
  FormatInput input(fmt);
  if (probe) check(avformat_find_stream_info(fmt, nullptr), "cannot read " + path);
  return input;
}

// A video file opened for decoding: its best video stream and a decoder on
// it, with a packet and a frame to read them through; all freed with it.
struct VideoInput {
  explicit VideoInput(const std::string& path)
      : fmt(open_input(path, "cannot open video", true)), pkt(av_packet_alloc()), frame(av_frame_alloc()) {
    stream = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    check(stream, "no video stream in " + path);
    const AVCodecParameters* par = parameters();
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    if (!codec) throw std::runtime_error(path + ": no decoder for its video");
    dec.reset(avcodec_alloc_context3(codec));
    check(avcodec_parameters_to_context(dec.get(), par), "decoder");
    check(avcodec_open2(dec.get(), codec, nullptr), "decoder");
  }
  const AVCodecParameters* parameters() const { return fmt->streams[stream]->codecpar; }
  // Feeds the stream's packets to the decoder (each shown to `packet`
  // first) and gives each decoded frame to `take` while `more` holds, then
  // drains the decoder (unless stopped).
  template <class Packet, class Take>
  void decode(const bool& more, Packet&& packet, Take&& take) {
    while (more && av_read_frame(fmt.get(), pkt.get()) >= 0) {
      if (pkt->stream_index == stream) {
        packet(*pkt);
        if (avcodec_send_packet(dec.get(), pkt.get()) >= 0) receive(more, take);
      }
      av_packet_unref(pkt.get());
    }
    if (!more) return;
    avcodec_send_packet(dec.get(), nullptr);
    receive(more, take);
  }

  FormatInput fmt;
  std::unique_ptr<AVCodecContext, FreeCodec> dec;
  std::unique_ptr<AVPacket, FreePacket> pkt;
  std::unique_ptr<AVFrame, FreeFrame> frame;
  int stream = -1;

 private:
  template <class Take>
  void receive(const bool& more, Take& take) {
    while (more && avcodec_receive_frame(dec.get(), frame.get()) >= 0) take(*frame);
  }
};

// The frames are read back as data (`ovaldem band MOVIE`), so the colour
// conversions round exactly: swscale's fast paths truncate, and a viridis
// colour came back 1-2 units low in every channel even from a lossless
// (crf 0) movie, which biased the inverted displacement by up to 1.2% of the
// colour range. Full chroma interpolation on the way back, too.
constexpr int kSwsFlags = SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT | SWS_FULL_CHR_H_INP;

// BT.709 coefficients for RGB -> YUV, limited range.
void set_bt709(SwsContext* sws, bool to_yuv) {
  const int* coeffs = sws_getCoefficients(SWS_CS_ITU709);
  if (to_yuv)
    sws_setColorspaceDetails(sws, coeffs, 1, coeffs, 0, 0, 1 << 16, 1 << 16);
  else
    sws_setColorspaceDetails(sws, coeffs, 0, coeffs, 1, 0, 1 << 16, 1 << 16);
}

// x264's assembly for this CPU without its AVX-512 code, as an x264
// parameter (":asm=FLAGS", the X264_CPU_* bits of x264.h, core 164; "" off
// x86-64, where x264 chooses). With it, one `ovaldem movie` command (nine
// states of the tiny case, --width 400 --crf 30 --stress-panel: 824 x 532
// frames) wrote three different files in eight runs from the same frames,
// on an AVX-512 EPYC; without it, eight identical ones. The flags are the
// CPU's own (x264 does not check them, and one it lacks would be an illegal
// instruction), with the two tuning bits x264 sets on such CPUs.
std::string x264_cpu_params() {
#if defined(__x86_64__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;  // (clang's __builtin_cpu_supports has no "lzcnt")
  const bool lzcnt = __get_cpuid(0x80000001, &eax, &ebx, &ecx, &edx) && (ecx & (1u << 5)) != 0;
  struct Flag {
    bool has;
    unsigned bit;
  };
  const Flag flags[] = {{true, 0},  // MMX
                        {__builtin_cpu_supports("sse") != 0, 1},
                        {__builtin_cpu_supports("sse") != 0, 2},
                        {__builtin_cpu_supports("sse2") != 0, 3},
                        {lzcnt, 4},
                        {__builtin_cpu_supports("sse3") != 0, 5},
                        {__builtin_cpu_supports("ssse3") != 0, 6},
                        {__builtin_cpu_supports("sse4.1") != 0, 7},
                        {__builtin_cpu_supports("sse4.2") != 0, 8},
                        {__builtin_cpu_supports("avx") != 0, 9},
                        {__builtin_cpu_supports("xop") != 0, 10},
                        {__builtin_cpu_supports("fma4") != 0, 11},
                        {__builtin_cpu_supports("fma") != 0, 12},
                        {__builtin_cpu_supports("bmi") != 0, 13},
                        {__builtin_cpu_supports("bmi2") != 0, 14},
                        {__builtin_cpu_supports("avx2") != 0, 15},
                        {true, 18},                                   // CACHELINE_64
                        {__builtin_cpu_supports("ssse3") != 0, 20}};  // SSE2_IS_FAST
  unsigned mask = 0;
  for (const Flag& f : flags)
    if (f.has) mask |= 1u << f.bit;
  return ":asm=" + std::to_string(mask);
#else
  return "";
#endif
}

// libavformat buffers its writes and keeps a failed one (a full disk, a
// file-size limit) in pb->error, which av_interleaved_write_frame need not
// return: ask after each write, and of the final flush and close.
void check_written(AVFormatContext* fmt, int code, const std::string& path) {
  check(code, "cannot write " + path);
  if (fmt->pb && fmt->pb->error < 0) check(fmt->pb->error, "cannot write " + path);
}
void close_written(AVFormatContext* fmt, const std::string& path) {
  check_written(fmt, av_write_trailer(fmt), path);
  check(avio_closep(&fmt->pb), "cannot write " + path);
}

// Stream-copies `in` into `out` with the index moved to the front, through a
// temporary name: a failed or killed copy leaves no file named `out`.
void remux_faststart(const std::string& in, const std::string& final_out) {
  const std::string out = final_out + ".faststart";
  const FormatInput input = open_input(in, "cannot reopen", true);
  AVFormatContext* src = input.get();
  AVFormatContext* dst = nullptr;
  auto cleanup = [&] {
    if (dst && dst->pb) avio_closep(&dst->pb);
    avformat_free_context(dst);
  };
  try {
    check(avformat_alloc_output_context2(&dst, nullptr, "mp4", out.c_str()), "cannot write " + out);
    for (unsigned k = 0; k < src->nb_streams; ++k) {
      AVStream* s = avformat_new_stream(dst, nullptr);
      check(avcodec_parameters_copy(s->codecpar, src->streams[k]->codecpar), "cannot copy the stream");
      s->codecpar->codec_tag = 0;
      s->time_base = src->streams[k]->time_base;
    }
    check(avio_open(&dst->pb, out.c_str(), AVIO_FLAG_WRITE), "cannot write " + out);
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "movflags", "+faststart+use_metadata_tags", 0);
    av_dict_copy(&dst->metadata, src->metadata, 0);
    const int header = avformat_write_header(dst, &opts);
    av_dict_free(&opts);
    check(header, "cannot write " + out);
    AVPacket* pkt = av_packet_alloc();
    while (av_read_frame(src, pkt) >= 0) {
      av_packet_rescale_ts(pkt, src->streams[pkt->stream_index]->time_base, dst->streams[pkt->stream_index]->time_base);
      pkt->pos = -1;
      const int w = av_interleaved_write_frame(dst, pkt);
      av_packet_unref(pkt);
      try {
        check_written(dst, w, final_out);
      } catch (...) {
        av_packet_free(&pkt);
        throw;
      }
    }
    av_packet_free(&pkt);
    close_written(dst, final_out);
  } catch (...) {
    cleanup();
    std::remove(out.c_str());
    throw;
  }
  cleanup();
  if (std::rename(out.c_str(), final_out.c_str()) != 0) {
    std::remove(out.c_str());
    throw std::runtime_error("cannot write " + final_out + ": " + std::strerror(errno));
  }
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path, part;
  int width = 0, height = 0;
  long frames = 0;
  bool finished = false;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;

  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "video encoder");
      packet->duration = 1;  // libx264 leaves it 0: the last frame would be lost
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check_written(fmt, av_interleaved_write_frame(fmt, packet), part);
    }
  }
  void close() {
    if (fmt && fmt->pb) avio_closep(&fmt->pb);
    avformat_free_context(fmt);
    fmt = nullptr;
    avcodec_free_context(&codec);
    sws_freeContext(sws);
    sws = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, const VideoOptions& o)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.part = path + ".part";
  m.width = width;
  m.height = height;
  if (width < 2 || height < 2 || width % 2 || height % 2)
    throw std::runtime_error("video frames must have even width and height, not " + std::to_string(width) + " x " +
                             std::to_string(height));
  if (o.fps < 1 || o.fps > 240) throw std::runtime_error("video fps must lie in 1..240");
  av_log_set_level(AV_LOG_ERROR);  // libx264 otherwise prints its statistics
  if (o.crf < 0 || o.crf > 51) throw std::runtime_error("video crf must lie in 0..51");
  try {
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (!h264) throw std::runtime_error("libavcodec has no libx264 encoder");
    check(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.part.c_str()), "cannot write " + path);
    m.stream = avformat_new_stream(m.fmt, nullptr);
    m.codec = avcodec_alloc_context3(h264);
    m.codec->width = width;
    m.codec->height = height;
    m.codec->time_base = {1, o.fps};
    m.codec->framerate = {o.fps, 1};
    m.codec->gop_size = o.fps;  // a keyframe, hence a fragment, every second
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->color_primaries = AVCOL_PRI_BT709;
    m.codec->color_trc = AVCOL_TRC_BT709;
    m.codec->colorspace = AVCOL_SPC_BT709;
    m.codec->color_range = AVCOL_RANGE_MPEG;
    if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    m.codec->thread_count = o.threads;
    check(av_opt_set(m.codec->priv_data, "preset", o.preset.c_str(), 0), "video preset '" + o.preset + "'");
    // x264 drops the small coefficients of predicted blocks (the inter
    // deadzone, DCT decimation): where an element's colour changes by a unit
    // or two a frame, as a growing displacement field's does, the P-frames
    // keep the old colour and the profile read from the movie lags the field
    // (issue 19: an erf band read 4.3% too wide at crf 20, 7.5% at crf 30).
    // Without them: 2.9% and 4.5%, for files a third to two fifths larger
    // (the demo's movie: 16.6 MB instead of 11.7).
    std::string params = "deadzone-inter=0:no-dct-decimate=1";
    // Without lookahead x264 holds two or three frames, not a dozen (at
    // 1920 x 2470 each costs some 35 MB): no macroblock tree, no B-frames.
    if (!o.lookahead) params += ":rc-lookahead=0:mbtree=0:bframes=0";
    params += x264_cpu_params();
    check(av_opt_set(m.codec->priv_data, "x264-params", params.c_str(), 0), "video x264 parameters");
    check(av_opt_set(m.codec->priv_data, "crf", std::to_string(o.crf).c_str(), 0), "video crf");
    check(avcodec_open2(m.codec, h264, nullptr), "cannot open the H.264 encoder");
    check(avcodec_parameters_from_context(m.stream->codecpar, m.codec), "video stream");
    m.stream->time_base = m.codec->time_base;
    check(avio_open(&m.fmt->pb, m.part.c_str(), AVIO_FLAG_WRITE), "cannot write " + m.part);
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "movflags", "frag_keyframe+empty_moov+default_base_moof+use_metadata_tags", 0);
    for (const auto& [key, value] : o.tags) av_dict_set(&m.fmt->metadata, key.c_str(), value.c_str(), 0);
    av_dict_set(&opts, "flush_packets", "1", 0);
    const int header = avformat_write_header(m.fmt, &opts);
    av_dict_free(&opts);
    check(header, "cannot write " + m.part);
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, kSwsFlags, nullptr,
                           nullptr, nullptr);
    if (!m.sws) throw std::runtime_error("swscale: no RGB to YUV conversion");
    set_bt709(m.sws, true);
    m.frame = av_frame_alloc();
    m.frame->format = AV_PIX_FMT_YUV420P;
    m.frame->width = width;
    m.frame->height = height;
    check(av_frame_get_buffer(m.frame, 0), "video frame");
    m.packet = av_packet_alloc();
  } catch (...) {
    m.close();
    std::remove(m.part.c_str());
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!impl_->finished && impl_->fmt) {
    // Abandoned: flush what the muxer holds; the fragmented .part stays playable.
    try {
      avcodec_send_frame(impl_->codec, nullptr);
      impl_->drain();
      av_write_trailer(impl_->fmt);
    } catch (...) {
    }
  }
  impl_->close();
}

long VideoEncoder::frames() const { return impl_->frames; }

void VideoEncoder::add(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height) throw std::runtime_error("video frame size changed");
  check(av_frame_make_writable(m.frame), "video frame");
  const std::uint8_t* src[1] = {img.rgb.data()};
  const int stride[1] = {3 * img.width};
  sws_scale(m.sws, src, stride, 0, img.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  check(avcodec_send_frame(m.codec, m.frame), "video encoder");
  m.drain();
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;  // from here on, once: a failed flush or trailer is not retried by the destructor
  check(avcodec_send_frame(m.codec, nullptr), "video encoder");
  m.drain();
  close_written(m.fmt, m.part);
  m.close();
  remux_faststart(m.part, m.path);
  std::remove(m.part.c_str());
}

VideoInfo probe_video(const std::string& path) {
  VideoInput in(path);
  VideoInfo info;
  const AVCodecParameters* par = in.parameters();
  info.codec = avcodec_get_name(par->codec_id);
  for (const AVDictionaryEntry* e = nullptr; (e = av_dict_get(in.fmt->metadata, "", e, AV_DICT_IGNORE_SUFFIX));)
    info.tags.emplace_back(e->key, e->value);
  info.width = par->width;
  info.height = par->height;
  int64_t first = INT64_MAX, last_end = 0;  // presentation span of the packets
  const bool all = true;
  in.decode(
      all,
      [&](const AVPacket& pkt) {
        first = std::min<int64_t>(first, pkt.pts);
        last_end = std::max<int64_t>(last_end, pkt.pts + pkt.duration);
      },
      [&](const AVFrame&) { ++info.frames; });
  const AVRational tb = in.fmt->streams[in.stream]->time_base;
  if (info.frames > 0) info.duration = static_cast<double>(last_end - first) * tb.num / tb.den;
  return info;
}

std::vector<std::pair<std::string, std::string>> video_tags(const std::string& path) {
  const FormatInput fmt = open_input(path, "cannot open video", false);
  std::vector<std::pair<std::string, std::string>> tags;
  for (const AVDictionaryEntry* e = nullptr; (e = av_dict_get(fmt->metadata, "", e, AV_DICT_IGNORE_SUFFIX));)
    tags.emplace_back(e->key, e->value);
  return tags;
}

long for_each_frame(const std::string& path, const std::function<bool(long, const Image&)>& visit) {
  // A cut file's last fragment is corrupt by nature: libav's complaints about
  // it are no news (errors that matter are thrown below, naming the path).
  av_log_set_level(AV_LOG_FATAL);
  VideoInput in(path);
  std::unique_ptr<SwsContext, FreeScaler> sws;
  Image out;
  long seen = 0;
  bool more = true;
  // A cut file (a killed run's .part) ends where its last complete
  // fragment does: the read stops there, not with an error.
  in.decode(
      more, [](const AVPacket&) {},
      [&](const AVFrame& frame) {
        if (out.width != frame.width || out.height != frame.height) {
          out = Image(frame.width, frame.height, {0, 0, 0});
          sws.reset(sws_getContext(frame.width, frame.height, static_cast<AVPixelFormat>(frame.format), frame.width,
                                   frame.height, AV_PIX_FMT_RGB24, kSwsFlags, nullptr, nullptr, nullptr));
          if (!sws) throw std::runtime_error(path + ": swscale: no conversion to RGB");
          set_bt709(sws.get(), false);
        }
        std::uint8_t* dst[1] = {out.rgb.data()};
        const int stride[1] = {3 * out.width};
        sws_scale(sws.get(), frame.data, frame.linesize, 0, frame.height, dst, stride);
        more = visit(seen++, out);
      });
  return seen;
}

Image decode_frame(const std::string& path, long index) {
  Image out;
  bool found = false;
  for_each_frame(path, [&](long k, const Image& frame) {
    if (k != index) return true;
    out = frame;
    found = true;
    return false;
  });
  if (!found) throw std::runtime_error(path + " has no frame " + std::to_string(index));
  return out;
}

}  // namespace ovaldem::render
