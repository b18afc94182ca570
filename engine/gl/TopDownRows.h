// GL reads images bottom row first; files and tests want the top row first.
#pragma once

#include <algorithm>
#include <vector>

namespace tessera::gl {

/// The rows of a bottom-up RGBA image (width x height, 4 values a pixel) in top-down order.
template <class T>
std::vector<T> topDownRows(const std::vector<T>& bottomUp, int width, int height) {
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<T> topDown(bottomUp.size());
    for (int y = 0; y < height; ++y)
        std::copy_n(bottomUp.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)), row,
                    topDown.begin() + static_cast<std::ptrdiff_t>(row * y));
    return topDown;
}

}  // namespace tessera::gl
