// The interface between shadelab::core and its OpenImageIO module (libshadelab_oiio.so,
// oiio_module.cpp), which image_io.cpp loads with dlopen the first time an image is read or
// written in a format the core does not read or write itself, PNG and OpenEXR (image_io.h).
//
// Why a module: linking OpenImageIO pulls in ~260 shared libraries whose relocation and static
// initialisers cost ~0.35 s and ~130 MB at the start of every process, a `--help` included.
// Behind dlopen, only the processes that read or write a format other than PNG and OpenEXR pay
// for it.
//
// The interface is C: one exported function returns a table of function pointers. Nothing
// crosses it but plain values, and no C++ exception: every entry catches everything and
// returns a status; the message of the last failure on the calling thread is lastError()'s
// (valid until that thread's next call into the module). The core turns statuses into the
// InputErrors of image_io.h. Does not: validate paths, write atomically or check files
// before OpenImageIO sees them (the core does all three).
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

// Bumped on any change of the table below; the core refuses a module of another version.
#define SHADELAB_OIIO_MODULE_ABI 2
// The one symbol the module exports.
#define SHADELAB_OIIO_MODULE_ENTRY "shadelab_oiio_module"

enum ShadelabOiioStatus {
  SHADELAB_OIIO_OK = 0,
  SHADELAB_OIIO_NO_WRITER = 1,         // no OpenImageIO writer for the file's extension
  SHADELAB_OIIO_OPEN_FAILED = 2,       // the writer refused the file or the image's layout
  SHADELAB_OIIO_WRITE_FAILED = 3,      // writing the pixels or closing the file failed
  SHADELAB_OIIO_READ_OPEN_FAILED = 4,  // no reader could open the file
  SHADELAB_OIIO_READ_FAILED = 5,       // reading the pixels failed
  SHADELAB_OIIO_OUT_OF_MEMORY = 6,     // std::bad_alloc inside the module
  SHADELAB_OIIO_EXCEPTION = 7          // any other exception inside the module (lastError says which)
};

typedef struct ShadelabOiioReader ShadelabOiioReader;  // an open image file

typedef struct ShadelabOiioModule {
  int abi;  // SHADELAB_OIIO_MODULE_ABI

  const char* (*lastError)(void);

  // Writes width x height pixels of `channels` interleaved floats, rows top first, to `path`
  // in the format of its extension: as float when asFloat, else as 8-bit codes (codes8, the
  // core's quantisation of the same pixels; the float pixels are then unused).
  int (*write)(const char* path, int width, int height, int channels, const char* const* channelNames,
               const float* pixels, const unsigned char* codes8, int asFloat);

  // Opens `path` and reports its first subimage's size and channel count.
  int (*open)(const char* path, ShadelabOiioReader** reader, int* width, int* height, int* channels);
  // The name of channel c of an open reader ("" when the file names none); valid until close.
  const char* (*channelName)(ShadelabOiioReader* reader, int c);
  // Reads every pixel as float into width * height * channels floats.
  int (*read)(ShadelabOiioReader* reader, float* pixels);
  void (*close)(ShadelabOiioReader* reader);
  // Reads rows yBegin..yEnd-1 (counted from the image's first row) as float into
  // (yEnd - yBegin) * width * channels floats; rows are read in increasing order (interface 2).
  int (*readRows)(ShadelabOiioReader* reader, int yBegin, int yEnd, float* pixels);
} ShadelabOiioModule;

typedef const ShadelabOiioModule* (*ShadelabOiioModuleEntry)(void);

#ifdef __cplusplus
}
#endif
