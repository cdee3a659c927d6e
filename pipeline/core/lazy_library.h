#pragma once
/// @file
/// The one lazy loader of an optional shared library (CONVENTIONS.md: one of each shared piece).
/// Heavy or rarely used libraries (libtiff and its codecs, libjpeg for the report pages,
/// MuJoCo, the learned backend's OpenCV DNN plugin) are not linked into the commands: each is
/// opened with dlopen the first time it is needed (once per process, thread-safe) and its
/// functions are looked up by name, so that a command that does not use it never pays for
/// loading it. A library that is already loaded (a program that links it itself) is returned
/// by dlopen as it is.
///
/// @code
///   struct TiffApi { decltype(&::TIFFOpenExt) OpenExt = nullptr; ... };
///   static const LazyLibrary lib("libtiff.so.6");
///   static const TiffApi api = [] { TiffApi a; lib.Bind(&a.OpenExt, "TIFFOpenExt"); ...; return a; }();
///   if (!lib.error().empty()) throw ...;   // names the library and dlopen's reason
/// @endcode

#include <mutex>
#include <string>
#include <type_traits>

namespace bifurc {

class LazyLibrary {
 public:
  /// `name`: a soname ("libtiff.so.6", searched as dlopen does) or a path. Nothing is loaded
  /// until a member below is called.
  explicit LazyLibrary(std::string name) : name_(std::move(name)) {}
  LazyLibrary(const LazyLibrary&) = delete;
  LazyLibrary& operator=(const LazyLibrary&) = delete;

  /// The name it was made with.
  const std::string& name() const { return name_; }

  /// Loads the library (the first call only) and returns why loading or a Bind failed: empty
  /// when every symbol asked for so far was found.
  std::string error() const;

  /// Loads the library (the first call only); false when dlopen failed (error() says why).
  bool loaded() const;

  /// The address of `symbol`, or null (and error() says which symbol) when the library did not
  /// load or has no such symbol. Loads the library first.
  void* Symbol(const char* symbol) const;

  /// Sets `*function` to the library's `symbol` (null when missing, see error()).
  template <typename F>
  void Bind(F** function, const char* symbol) const {
    static_assert(std::is_function_v<F>, "Bind takes a pointer to a function pointer");
    *function = reinterpret_cast<F*>(Symbol(symbol));
  }

 private:
  void Load() const;

  std::string name_;
  mutable std::once_flag once_;
  mutable std::mutex mutex_;  // guards error_ after the load
  mutable void* handle_ = nullptr;
  mutable std::string error_;
};

}  // namespace bifurc
