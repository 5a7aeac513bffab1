/* Footing's in-process video decoder: the few FFmpeg calls `src/media/libav.rs` needs, behind a
 * small C API of plain integers and pointers, so that no FFmpeg struct layout crosses into Rust
 * (the same Rust code works with every FFmpeg this compiles against: 4.x to 7.x).
 *
 * FFmpeg's libraries are loaded at run time (dlopen, by the sonames of the headers compiled
 * against), not linked: linked, their ~130 dependencies cost every `footing` process ~40 ms
 * before main (measured), and a machine without them could not start the binary at all. Here
 * a command that opens no video never loads them, and where they are missing video decodes
 * through the `ffmpeg` program.
 *
 * One decoder is used by one thread at a time (the Rust side holds it behind a mutex). */
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/mem.h>
#include <libswscale/swscale.h>

/* Every FFmpeg function used, by library; called as AV(name)(...). */
#define FT_AVUTIL(X) X(av_frame_alloc) X(av_frame_free) X(av_strerror) X(av_log_set_level) X(av_malloc) X(av_free)
#define FT_SWSCALE(X)                                                                                                   \
    X(sws_getContext) X(sws_freeContext) X(sws_getColorspaceDetails) X(sws_setColorspaceDetails) X(sws_getCoefficients) \
    X(sws_scale)
#define FT_AVCODEC(X)                                                                                                    \
    X(avcodec_find_decoder) X(avcodec_alloc_context3) X(avcodec_parameters_to_context) X(avcodec_open2) X(avcodec_free_context) \
    X(avcodec_flush_buffers) X(avcodec_send_packet) X(avcodec_receive_frame) X(av_packet_alloc) X(av_packet_free)             \
    X(av_packet_unref) X(avcodec_version)
#define FT_AVFORMAT(X)                                                                                                   \
    X(avformat_open_input) X(avformat_find_stream_info) X(avformat_close_input) X(avformat_seek_file) X(av_seek_frame)        \
    X(av_read_frame)

#define FT_POINTER(f) static __typeof__(f) *ft_##f;
FT_AVUTIL(FT_POINTER)
FT_SWSCALE(FT_POINTER)
FT_AVCODEC(FT_POINTER)
FT_AVFORMAT(FT_POINTER)
#define AV(f) ft_##f

#define FT_STR2(x) #x
#define FT_STR(x) FT_STR2(x)

static int ft_open_library(const char *name, void **handle, char *err, size_t errlen) {
    *handle = NULL;
#ifdef FT_LIBDIR
    /* The folder pkg-config named at build time first (an FFmpeg outside the loader's path). */
    char in_dir[4096];
    if (snprintf(in_dir, sizeof in_dir, "%s/%s", FT_LIBDIR, name) < (int)sizeof in_dir) *handle = dlopen(in_dir, RTLD_NOW | RTLD_LOCAL);
#endif
    if (!*handle) *handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!*handle) {
        const char *why = dlerror();
        snprintf(err, errlen, "%s", why ? why : name);
        return -1;
    }
    return 0;
}

#define FT_RESOLVE(f)                                                                           \
    if (!(ft_##f = (__typeof__(ft_##f))dlsym(handle, #f))) {                                   \
        snprintf(err, errlen, "%s has no %s: not the FFmpeg this was built against", name, #f); \
        return -1;                                                                              \
    }

/* Load the four libraries (once: the Rust side calls this under a `OnceLock`). 0, or -1 with
 * the cause in `err`. */
int ft_load(char *err, size_t errlen) {
    void *handle;
    const char *name;
#define FT_LIBRARY(file, major, functions)                            \
    name = file ".so." FT_STR(major);                                 \
    if (ft_open_library(name, &handle, err, errlen)) return -1;       \
    functions(FT_RESOLVE)
    FT_LIBRARY("libavutil", LIBAVUTIL_VERSION_MAJOR, FT_AVUTIL)
    FT_LIBRARY("libswscale", LIBSWSCALE_VERSION_MAJOR, FT_SWSCALE)
    FT_LIBRARY("libavcodec", LIBAVCODEC_VERSION_MAJOR, FT_AVCODEC)
    FT_LIBRARY("libavformat", LIBAVFORMAT_VERSION_MAJOR, FT_AVFORMAT)
#undef FT_LIBRARY
    AV(av_log_set_level)(AV_LOG_QUIET);
    return 0;
}

typedef struct FtDecoder {
    AVFormatContext *fmt;
    AVCodecContext *codec;
    AVPacket *pkt;
    AVFrame *frame;
    struct SwsContext *sws;
    int stream;
    /* The end of the file was reached and the decoder is being drained. */
    int draining;
    /* A keyframe has gone to the decoder since the last seek: packets before it are dropped,
     * as the decoder could only show them damaged. */
    int seen_key;
    /* Packets whose pts is below this are decoded only if other frames refer to them
     * (AVDISCARD_NONREF): frames before a seek's target are never shown. */
    int64_t skip_before;
    int may_skip;
    /* What `sws` converts (its source size and format, the output size), and the colour
     * matrix and range last set on it (-1: none yet). */
    int sws_in_w, sws_in_h, sws_format, sws_out_w, sws_out_h;
    int sws_space, sws_full;
    /* What swscale writes into: rows padded to 64 bytes plus a spare row, as its SIMD paths
     * may write a little past a row's end; copied packed into the caller's buffer. */
    uint8_t *scratch;
    size_t scratch_size;
} FtDecoder;

static void ft_error(char *err, size_t len, const char *what, int code) {
    char cause[AV_ERROR_MAX_STRING_SIZE] = {0};
    if (code < 0) {
        AV(av_strerror)(code, cause, sizeof cause);
        snprintf(err, len, "%s: %s", what, cause);
    } else {
        snprintf(err, len, "%s", what);
    }
}

void ft_close(FtDecoder *d) {
    if (!d) return;
    AV(sws_freeContext)(d->sws);
    AV(av_free)(d->scratch);
    AV(av_frame_free)(&d->frame);
    AV(av_packet_free)(&d->pkt);
    AV(avcodec_free_context)(&d->codec);
    AV(avformat_close_input)(&d->fmt);
    free(d);
}

/* Open `url`'s first video stream (what `ffmpeg -map 0:v:0` takes) with `threads` decoding
 * threads. NULL on failure, with the cause in `err`. */
FtDecoder *ft_open(const char *url, int threads, char *err, size_t errlen) {
    FtDecoder *d = calloc(1, sizeof *d);
    if (!d) {
        ft_error(err, errlen, "out of memory", 0);
        return NULL;
    }
    d->stream = -1;
    d->sws_space = -1;
    d->skip_before = INT64_MIN;
    int ret = AV(avformat_open_input)(&d->fmt, url, NULL, NULL);
    if (ret < 0) {
        ft_error(err, errlen, "opening", ret);
        goto fail;
    }
    ret = AV(avformat_find_stream_info)(d->fmt, NULL);
    if (ret < 0) {
        ft_error(err, errlen, "reading stream info", ret);
        goto fail;
    }
    for (unsigned i = 0; i < d->fmt->nb_streams; i++) {
        AVStream *st = d->fmt->streams[i];
        if (d->stream < 0 && st->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
            d->stream = (int)i;
        } else {
            /* The demuxer then skips what is not decoded (audio, other videos). */
            st->discard = AVDISCARD_ALL;
        }
    }
    if (d->stream < 0) {
        ft_error(err, errlen, "no video stream", 0);
        goto fail;
    }
    AVStream *st = d->fmt->streams[d->stream];
    const AVCodec *decoder = AV(avcodec_find_decoder)(st->codecpar->codec_id);
    if (!decoder) {
        ft_error(err, errlen, "no decoder for this codec in the linked FFmpeg", 0);
        goto fail;
    }
    d->codec = AV(avcodec_alloc_context3)(decoder);
    d->pkt = AV(av_packet_alloc)();
    d->frame = AV(av_frame_alloc)();
    if (!d->codec || !d->pkt || !d->frame) {
        ft_error(err, errlen, "out of memory", 0);
        goto fail;
    }
    ret = AV(avcodec_parameters_to_context)(d->codec, st->codecpar);
    if (ret < 0) {
        ft_error(err, errlen, "codec parameters", ret);
        goto fail;
    }
    /* Frames nothing refers to may be skipped before a seek's target only where "non-reference"
     * means exactly that (in HEVC a sub-layer non-reference picture can still be referenced
     * by a higher temporal layer). */
    enum AVCodecID id = st->codecpar->codec_id;
    d->may_skip = id == AV_CODEC_ID_H264 || id == AV_CODEC_ID_MPEG4 || id == AV_CODEC_ID_MPEG2VIDEO || id == AV_CODEC_ID_MPEG1VIDEO;
    d->codec->pkt_timebase = st->time_base;
    d->codec->thread_count = threads;
    ret = AV(avcodec_open2)(d->codec, decoder, NULL);
    if (ret < 0) {
        ft_error(err, errlen, "opening the decoder", ret);
        goto fail;
    }
    return d;
fail:
    ft_close(d);
    return NULL;
}

/* The stream's coded size, time base, and the file's start time in microseconds (what the
 * `ffmpeg` program subtracts from every timestamp; 0 when unknown). */
void ft_info(const FtDecoder *d, int *width, int *height, int *tb_num, int *tb_den, int64_t *start_us) {
    const AVStream *st = d->fmt->streams[d->stream];
    *width = st->codecpar->width;
    *height = st->codecpar->height;
    *tb_num = st->time_base.num;
    *tb_den = st->time_base.den;
    *start_us = d->fmt->start_time == AV_NOPTS_VALUE ? 0 : d->fmt->start_time;
}

/* Seek to the keyframe at or before `ts` (the stream's time base; INT64_MIN: the file's start)
 * and reset the decoder (what it skips is `ft_skip_before`'s). */
int ft_seek(FtDecoder *d, int64_t ts, char *err, size_t errlen) {
    int ret;
    if (ts == INT64_MIN) {
        ret = AV(avformat_seek_file)(d->fmt, -1, INT64_MIN, INT64_MIN, INT64_MIN, 0);
        if (ret < 0) ret = AV(av_seek_frame)(d->fmt, d->stream, INT64_MIN, AVSEEK_FLAG_BACKWARD | AVSEEK_FLAG_ANY);
    } else {
        ret = AV(avformat_seek_file)(d->fmt, d->stream, INT64_MIN, ts, ts, 0);
    }
    if (ret < 0) {
        ft_error(err, errlen, "seeking", ret);
        return ret;
    }
    AV(avcodec_flush_buffers)(d->codec);
    d->draining = 0;
    d->seen_key = 0;
    return 0;
}

/* Packets with pts below `skip_before` are from now on decoded only if frames refer to them. */
void ft_skip_before(FtDecoder *d, int64_t skip_before) {
    d->skip_before = skip_before;
}

/* Decode the next frame in presentation order. 1: a frame, its pts (or libavcodec's guess
 * where it has none) in `ts` (the stream's time base; INT64_MIN when there is neither); 0: the end of the stream; < 0: an
 * error, the cause in `err`. A read error ends the stream, as it does for the `ffmpeg`
 * program; a damaged packet or frame is skipped. */
int ft_next(FtDecoder *d, int64_t *ts, char *err, size_t errlen) {
    /* A frame that fails to decode is skipped, as the `ffmpeg` program skips it; a run of them
     * is a stream this decoder cannot read. */
    int failures = 0;
    for (;;) {
        int ret = AV(avcodec_receive_frame)(d->codec, d->frame);
        if (ret == 0) {
            /* The frame's own pts (the probe's times are packet pts), else libavcodec's guess
             * (AVI: from dts, as the `ffmpeg` program guesses it). Not best_effort_timestamp
             * alone: after one tie in the pts it may switch to dts for good, frames off. */
            int64_t t = d->frame->pts != AV_NOPTS_VALUE ? d->frame->pts : d->frame->best_effort_timestamp;
            *ts = t == AV_NOPTS_VALUE ? INT64_MIN : t;
            return 1;
        }
        if (ret == AVERROR_EOF) return 0;
        if (ret != AVERROR(EAGAIN)) {
            if (++failures <= 64) continue;
            ft_error(err, errlen, "decoding", ret);
            return ret;
        }
        if (d->draining) return 0;
        ret = AV(av_read_frame)(d->fmt, d->pkt);
        if (ret < 0) {
            d->draining = 1;
            AV(avcodec_send_packet)(d->codec, NULL);
            continue;
        }
        int wanted = d->pkt->stream_index == d->stream && (d->seen_key || (d->pkt->flags & AV_PKT_FLAG_KEY));
        if (wanted) {
            d->seen_key = 1;
            int before = d->may_skip && d->pkt->pts != AV_NOPTS_VALUE && d->pkt->pts < d->skip_before;
            d->codec->skip_frame = before ? AVDISCARD_NONREF : AVDISCARD_DEFAULT;
            AV(avcodec_send_packet)(d->codec, d->pkt);
        }
        AV(av_packet_unref)(d->pkt);
    }
}

/* The frame `ft_next` returned last, as packed RGB24 of `width` x `height` (scaled when the
 * stream changed size, as the `ffmpeg` program does), with the frame's own colour matrix and
 * range. */
int ft_rgb(FtDecoder *d, uint8_t *out, int width, int height, char *err, size_t errlen) {
    const AVFrame *f = d->frame;
    if (f->width <= 0 || f->height <= 0 || f->format < 0) {
        ft_error(err, errlen, "the decoder returned an empty frame", 0);
        return -1;
    }
    /* The JPEG formats are their plain ones at full range (what swscale makes of them anyway;
     * named so, a kept context matches the next frame's). */
    enum AVPixelFormat format = (enum AVPixelFormat)f->format;
    int full = f->color_range == AVCOL_RANGE_JPEG;
    switch (format) {
    case AV_PIX_FMT_YUVJ420P: format = AV_PIX_FMT_YUV420P; full = 1; break;
    case AV_PIX_FMT_YUVJ422P: format = AV_PIX_FMT_YUV422P; full = 1; break;
    case AV_PIX_FMT_YUVJ444P: format = AV_PIX_FMT_YUV444P; full = 1; break;
    case AV_PIX_FMT_YUVJ440P: format = AV_PIX_FMT_YUV440P; full = 1; break;
    default: break;
    }
    if (!d->sws || f->width != d->sws_in_w || f->height != d->sws_in_h || (int)format != d->sws_format || width != d->sws_out_w ||
        height != d->sws_out_h) {
        AV(sws_freeContext)(d->sws);
        d->sws_space = -1;
        d->sws = AV(sws_getContext)(f->width, f->height, format, width, height, AV_PIX_FMT_RGB24, SWS_BICUBIC, NULL, NULL, NULL);
        if (!d->sws) {
            ft_error(err, errlen, "no conversion from this pixel format to RGB", 0);
            return -1;
        }
        d->sws_in_w = f->width;
        d->sws_in_h = f->height;
        d->sws_format = (int)format;
        d->sws_out_w = width;
        d->sws_out_h = height;
    }
    /* The matrix and range the frame says it has (what the `ffmpeg` program's scale filter
     * applies). */
    int space = f->colorspace == AVCOL_SPC_UNSPECIFIED ? SWS_CS_DEFAULT : (int)f->colorspace;
    if (space != d->sws_space || full != d->sws_full) {
        int *inv, *table, src_range, dst_range, brightness, contrast, saturation;
        if (AV(sws_getColorspaceDetails)(d->sws, &inv, &src_range, &table, &dst_range, &brightness, &contrast, &saturation) >= 0) {
            AV(sws_setColorspaceDetails)(d->sws, AV(sws_getCoefficients)(space), full, table, dst_range, brightness, contrast, saturation);
        }
        d->sws_space = space;
        d->sws_full = full;
    }
    size_t row = (size_t)width * 3, padded = (row + 63) & ~(size_t)63, need = padded * ((size_t)height + 1);
    if (need > d->scratch_size) {
        AV(av_free)(d->scratch);
        d->scratch = AV(av_malloc)(need);
        d->scratch_size = d->scratch ? need : 0;
        if (!d->scratch) {
            ft_error(err, errlen, "out of memory", 0);
            return -1;
        }
    }
    uint8_t *dst[4] = {d->scratch, NULL, NULL, NULL};
    int stride[4] = {(int)padded, 0, 0, 0};
    if (AV(sws_scale)(d->sws, (const uint8_t *const *)f->data, f->linesize, 0, f->height, dst, stride) <= 0) {
        ft_error(err, errlen, "colour conversion failed", 0);
        return -1;
    }
    for (int y = 0; y < height; y++) memcpy(out + (size_t)y * row, d->scratch + (size_t)y * padded, row);
    return 0;
}

/* LIBAVCODEC_VERSION_INT of the library actually loaded. */
unsigned ft_version(void) { return AV(avcodec_version)(); }
