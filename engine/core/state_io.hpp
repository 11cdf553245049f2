// StateIO: one function per object describes its evolving state for checkpoints, both ways.
//
// An engine (or the scene, the store, the neighbour list) lists its state once:
//
//   void persist(StateIO& io) override { io("kicked", kicked_); io("strain", strain_); }
//
// When saving, each call appends a named entry to a byte buffer; when loading, each call reads
// the next entry back into the same member, after checking that its name and size match (a
// checkpoint of another scene or version is a ConfigError naming the entry). Values are raw
// bytes of trivially copyable types (numbers, Vec3, Sym6, Mat3, arrays of them), strings, and
// vectors of either; the byte order is the machine's (checkpoints restart on the same kind of
// machine).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/core/errors.hpp"

namespace mdsph {

class StateIO {
 public:
  // Saving: entries are appended to `buffer`.
  static StateIO saver(std::string& buffer) { return StateIO(&buffer, {}); }
  // Loading: entries are read from `data` (which must outlive the StateIO) from the start.
  static StateIO loader(std::string_view data) { return StateIO(nullptr, data); }

  bool saving() const { return out_ != nullptr; }
  bool loading() const { return out_ == nullptr; }
  bool at_end() const { return pos_ == in_.size(); }
  // Where loading is in the data (for messages): the section an error belongs to.
  void set_context(std::string context) { context_ = std::move(context); }

  template <class T>
  void operator()(std::string_view key, T& value) {
    if (saving()) {
      std::string bytes;
      encode(bytes, value);
      put_entry(key, bytes);
    } else {
      const std::string_view bytes = next_entry(key);
      std::size_t pos = 0;
      decode(bytes, pos, value, key);
      if (pos != bytes.size()) mismatch(key, "has " + std::to_string(bytes.size()) + " bytes");
    }
  }

  // Save `value` under `key`; on load, read the entry and require it to equal `value` (a scene
  // property that the restarted scene rebuilt itself: particle count, field names, groups).
  template <class T>
  void check(std::string_view key, const T& value, std::string_view what) {
    T copy = value;
    (*this)(key, copy);
    if (loading() && !(copy == value))
      throw ConfigError("the checkpoint does not match this scene: " + std::string(what) +
                        " differs (" + context_ + ", entry '" + std::string(key) + "')");
  }

  // Raw bytes of a contiguous array whose length the caller already knows and checked.
  void bytes(std::string_view key, void* data, std::size_t size) {
    if (saving()) {
      put_entry(key, std::string_view(static_cast<const char*>(data), size));
    } else {
      const std::string_view b = next_entry(key);
      if (b.size() != size)
        mismatch(key, "has " + std::to_string(b.size()) + " bytes, the scene needs " +
                          std::to_string(size));
      if (size) std::memcpy(data, b.data(), size);
    }
  }

 private:
  StateIO(std::string* out, std::string_view in) : out_(out), in_(in) {}

  // Copied as bytes: trivially copyable types and Eigen's fixed-size vectors and matrices
  // (plain arrays of doubles, but with user-written copy constructors).
  template <class T>
  static constexpr bool kRaw = std::is_trivially_copyable_v<T> || requires {
    T::RowsAtCompileTime + T::SizeAtCompileTime;
  };

  template <class T>
  static void encode(std::string& b, const T& v) {
    if constexpr (kRaw<T>) {
      b.append(reinterpret_cast<const char*>(&v), sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      encode(b, std::uint64_t(v.size()));
      b.append(v);
    } else if constexpr (requires {
                           v.first;
                           v.second;
                         }) {
      encode(b, v.first);
      encode(b, v.second);
    } else {  // std::vector<U>
      encode(b, std::uint64_t(v.size()));
      using U = typename T::value_type;
      if constexpr (kRaw<U>) {
        if (!v.empty()) b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(U));
      }
      else
        for (const auto& e : v) encode(b, e);
    }
  }

  template <class T>
  void decode(std::string_view b, std::size_t& pos, T& v, std::string_view key) const {
    auto take = [&](std::size_t n) {
      if (b.size() - pos < n) mismatch(key, "is shorter than its type");
      const char* p = b.data() + pos;
      pos += n;
      return p;
    };
    if constexpr (kRaw<T>) {
      std::memcpy(static_cast<void*>(&v), take(sizeof(T)), sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::uint64_t n = 0;
      decode(b, pos, n, key);
      v.assign(take(n), n);
    } else if constexpr (requires {
                           v.first;
                           v.second;
                         }) {
      decode(b, pos, v.first, key);
      decode(b, pos, v.second, key);
    } else {
      std::uint64_t n = 0;
      decode(b, pos, n, key);
      using U = typename T::value_type;
      if constexpr (kRaw<U>) {
        if (n > (b.size() - pos) / sizeof(U)) mismatch(key, "is shorter than its length");
        v.resize(n);
        const char* from = take(n * sizeof(U));
        if (n) std::memcpy(static_cast<void*>(v.data()), from, n * sizeof(U));  // no null dest
      } else {
        if (n > b.size() - pos) mismatch(key, "is shorter than its length");
        v.resize(n);
        for (auto& e : v) decode(b, pos, e, key);
      }
    }
  }

  void put_entry(std::string_view key, std::string_view bytes) {
    std::string& b = *out_;
    encode(b, std::uint32_t(key.size()));
    b.append(key);
    encode(b, std::uint64_t(bytes.size()));
    b.append(bytes);
  }

  std::string_view next_entry(std::string_view key) {
    std::size_t pos = pos_;
    std::uint32_t klen = 0;
    std::uint64_t len = 0;
    auto need = [&](std::size_t n) {
      if (in_.size() - pos < n) mismatch(key, "is missing (the checkpoint ends early)");
    };
    need(sizeof klen);
    std::memcpy(&klen, in_.data() + pos, sizeof klen);
    pos += sizeof klen;
    need(klen);
    const std::string_view found = in_.substr(pos, klen);
    pos += klen;
    if (found != key)
      throw ConfigError("the checkpoint does not match this scene: " + context_ + " has entry '" +
                        std::string(found) + "' where the scene expects '" + std::string(key) +
                        "'");
    need(sizeof len);
    std::memcpy(&len, in_.data() + pos, sizeof len);
    pos += sizeof len;
    need(len);
    pos_ = pos + len;
    return in_.substr(pos, len);
  }

  [[noreturn]] void mismatch(std::string_view key, const std::string& what) const {
    throw ConfigError("the checkpoint does not match this scene: " + context_ + ", entry '" +
                      std::string(key) + "' " + what);
  }

  std::string* out_;
  std::string_view in_;
  std::size_t pos_ = 0;
  std::string context_ = "checkpoint";
};

}  // namespace mdsph
