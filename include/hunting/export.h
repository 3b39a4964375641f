/* libhunting: symbol export macro.  Internal detail of the public headers. */
#ifndef HUNTING_EXPORT_H
#define HUNTING_EXPORT_H

#if defined(_WIN32) && defined(HUNTING_BUILDING_LIBRARY)
#define HUNTING_API __declspec(dllexport)
#elif defined(_WIN32)
#define HUNTING_API
#elif defined(__GNUC__) && __GNUC__ >= 4
#define HUNTING_API __attribute__((visibility("default")))
#else
#define HUNTING_API
#endif

#ifdef __cplusplus
#define HUNTING_BEGIN_DECLS extern "C" {
#define HUNTING_END_DECLS }
#else
#define HUNTING_BEGIN_DECLS
#define HUNTING_END_DECLS
#endif

#endif
