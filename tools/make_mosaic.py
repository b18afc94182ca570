#!/usr/bin/env python3
"""A seamless mosaic larger than one texture, for the large-map checks (issue 14).

Usage: tools/make_mosaic.py SRC.tif COPIES OUT_DIR

SRC is an uncompressed float32 baseline TIFF in strips (the shared heightmaps' `*_f32.tif`).
COPIES x COPIES copies of it are laid out with every other one mirrored, so that neighbours
share their border texels and the mosaic has no cliffs where copies meet (plain copies of a
real tile meet at steps of kilometres). Writes OUT_DIR/mosaic.f32 (raw little-endian float32)
and OUT_DIR/mosaic.vrt, which GDAL, and so `tessera render --heightmap`, reads. 14 copies of
the 1201^2 Everest tile make 16,801^2 texels, 1.13 GB.
"""
import array
import os
import struct
import sys


def read_tiff(path):
    data = open(path, 'rb').read()
    order = '<' if data[:2] == b'II' else '>'
    ifd = struct.unpack(order + 'I', data[4:8])[0]
    tags = {}
    for i in range(struct.unpack(order + 'H', data[ifd:ifd + 2])[0]):
        tag, kind, count, value = struct.unpack(order + 'HHII', data[ifd + 2 + 12 * i:ifd + 14 + 12 * i])
        if kind == 3 and count == 1 and order == '>':
            value >>= 16
        elif kind == 3 and count == 1:
            value &= 0xFFFF
        tags[tag] = (kind, count, value)

    def values(tag):
        kind, count, value = tags[tag]
        if count == 1:
            return [value]
        fmt = 'I' if kind == 4 else 'H'
        return list(struct.unpack(order + fmt * count, data[value:value + count * struct.calcsize(fmt)]))

    if tags.get(259, (3, 1, 1))[2] != 1 or tags.get(339, (3, 1, 3))[2] != 3 or tags.get(258, (3, 1, 32))[2] != 32:
        sys.exit(f'{path}: not an uncompressed float32 TIFF')
    width, height = tags[256][2], tags[257][2]
    pixels = array.array('f')
    for offset, size in zip(values(273), values(279)):
        pixels.frombytes(data[offset:offset + size])
    if order == '>':
        pixels.byteswap()
    return width, height, [pixels[r * width:(r + 1) * width] for r in range(height)]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, copies, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    width, height, rows = read_tiff(src)
    mirrored = [array.array('f', reversed(r)) for r in rows]
    step_x, step_z = width - 1, height - 1
    size_x, size_z = copies * step_x + 1, copies * step_z + 1
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'mosaic.f32'), 'wb') as f:
        for z in range(size_z):
            j, local = min(z // step_z, copies - 1), z - min(z // step_z, copies - 1) * step_z
            row = local if j % 2 == 0 else step_z - local
            line = array.array('f')
            for i in range(copies):
                piece = rows[row] if i % 2 == 0 else mirrored[row]
                line.extend(piece if i == copies - 1 else piece[:step_x])
            if sys.byteorder == 'big':
                line.byteswap()
            f.write(line.tobytes())
    with open(os.path.join(out, 'mosaic.vrt'), 'w') as f:
        f.write(f'<VRTDataset rasterXSize="{size_x}" rasterYSize="{size_z}">\n'
                f' <VRTRasterBand dataType="Float32" band="1" subClass="VRTRawRasterBand">\n'
                f'  <SourceFilename relativeToVRT="1">mosaic.f32</SourceFilename>\n'
                f'  <ImageOffset>0</ImageOffset><PixelOffset>4</PixelOffset><LineOffset>{4 * size_x}</LineOffset>'
                f'<ByteOrder>LSB</ByteOrder>\n </VRTRasterBand>\n</VRTDataset>\n')
    print(f'{out}/mosaic.vrt: {size_x} x {size_z} texels')


if __name__ == '__main__':
    main()
