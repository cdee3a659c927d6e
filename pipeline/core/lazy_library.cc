#include "pipeline/core/lazy_library.h"

#include <dlfcn.h>

namespace bifurc {

void LazyLibrary::Load() const {
  std::call_once(once_, [this] {
    // RTLD_LOCAL: the library's symbols are reached through Symbol() only.
    handle_ = dlopen(name_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      const char* why = dlerror();
      error_ = why != nullptr ? why : "dlopen failed";
    }
  });
}

std::string LazyLibrary::error() const {
  Load();
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

bool LazyLibrary::loaded() const {
  Load();
  return handle_ != nullptr;
}

void* LazyLibrary::Symbol(const char* symbol) const {
  Load();
  if (handle_ == nullptr) return nullptr;
  void* address = dlsym(handle_, symbol);
  if (address == nullptr) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = std::string("no symbol ") + symbol;
  }
  return address;
}

}  // namespace bifurc
