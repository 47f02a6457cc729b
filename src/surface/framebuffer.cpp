#include "surface/framebuffer.hpp"

#include <cstring>

namespace mgl {

void Framebuffer::attach(const SurfaceConfig& config, void* external, int width, int height,
                         int row_length, bool y_up) {
  const bool resized = width != width_ || height != height_;
  width_ = width;
  height_ = height;
  row_length_ = row_length > 0 ? row_length : width;
  y_up_ = y_up;
  depth_bits_ = config.depth_bits;
  stencil_bits_ = config.stencil_bits;
  accum_bits_ = config.accum_bits;
  depth_max_ = depth_bits_ >= 32 ? 0xFFFFFFFFu : (depth_bits_ > 0 ? (1u << depth_bits_) - 1u : 0u);

  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (external) {
    owned_color_.reset(0);
    color_base_ = external;
  } else {
    if (owned_color_.size() != static_cast<std::size_t>(row_length_) * static_cast<std::size_t>(height))
      owned_color_.reset(static_cast<std::size_t>(row_length_) * static_cast<std::size_t>(height));
    color_base_ = owned_color_.data();
  }
  auto* base = static_cast<std::uint32_t*>(color_base_);
  if (y_up_) {
    color_origin_ = base;
    color_stride_ = row_length_;
  } else {
    color_origin_ = base + static_cast<std::ptrdiff_t>(height - 1) * row_length_;
    color_stride_ = -static_cast<std::ptrdiff_t>(row_length_);
  }
  back_ = ColorView{color_origin_, color_stride_};
  front_ = ColorView{};
  draw_views_[0] = back_;
  draw_count_ = 1;
  draw_front_ = false;
  draw_back_ = true;
  read_origin_ = color_origin_;
  read_stride_ = color_stride_;
  // Ancillary buffers keep their contents when the same-sized buffer is re-bound,
  // as OSMesa keeps them across OSMesaMakeCurrent.
  if (resized || depth_.size() != (depth_bits_ ? pixels : 0)) depth_.reset(depth_bits_ ? pixels : 0);
  if (resized || stencil_.size() != (stencil_bits_ ? pixels : 0)) stencil_.reset(stencil_bits_ ? pixels : 0);
  if (resized || accum_.size() != (accum_bits_ ? pixels * 4 : 0)) accum_.reset(accum_bits_ ? pixels * 4 : 0);
}

void Framebuffer::attach_front(void* external, int row_length, bool y_up) {
  const std::ptrdiff_t length = row_length > 0 ? row_length : width_;
  std::uint32_t* base = static_cast<std::uint32_t*>(external);
  const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (base) {
    owned_front_.reset(0);
  } else {
    // Kept across a re-bind at the same size, as the back is.
    if (owned_front_.size() != pixels) owned_front_.reset(pixels);
    base = owned_front_.data();
  }
  front_ = y_up ? ColorView{base, length} : ColorView{base + static_cast<std::ptrdiff_t>(height_ - 1) * length, -length};
}

void Framebuffer::copy_back_to_front() {
  if (!has_front()) return;
  for (int y = 0; y < height_; ++y)
    std::memcpy(front_.origin + static_cast<std::ptrdiff_t>(y) * front_.stride,
                back_.origin + static_cast<std::ptrdiff_t>(y) * back_.stride, static_cast<std::size_t>(width_) * 4);
}

void Framebuffer::select_color(bool draw_front, bool draw_back, bool read_front) {
  draw_front_ = draw_front && has_front();
  draw_back_ = draw_back || !has_front();
  draw_count_ = 0;
  if (draw_back_) draw_views_[draw_count_++] = back_;
  if (draw_front_) draw_views_[draw_count_++] = front_;
  if (draw_count_ == 0) draw_views_[draw_count_++] = back_;  // GL_NONE: the colour mask writes nothing
  draw_color(0);
  const ColorView& read = read_front && has_front() ? front_ : back_;
  read_origin_ = read.origin;
  read_stride_ = read.stride;
}

void Framebuffer::save_depth_stencil() {
  if (saved_depth_.size() != depth_.size()) saved_depth_.reset(depth_.size());
  if (saved_stencil_.size() != stencil_.size()) saved_stencil_.reset(stencil_.size());
  if (!depth_.empty()) std::memcpy(saved_depth_.data(), depth_.data(), depth_.size() * sizeof(std::uint32_t));
  if (!stencil_.empty()) std::memcpy(saved_stencil_.data(), stencil_.data(), stencil_.size());
}

void Framebuffer::restore_depth_stencil() {
  if (!depth_.empty()) std::memcpy(depth_.data(), saved_depth_.data(), depth_.size() * sizeof(std::uint32_t));
  if (!stencil_.empty()) std::memcpy(stencil_.data(), saved_stencil_.data(), stencil_.size());
}

}  // namespace mgl
