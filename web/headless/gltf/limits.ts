/**
 * What a glTF scene may cost before the editor refuses it (checked on the JSON, before any
 * decoding allocates). Documented for users in docs/formats.md, "Opening scenes".
 */

const MiB = 1024 * 1024;
const GiB = 1024 * MiB;

/** One chosen file (the .glb/.gltf, a .bin, a texture) larger than this is refused unread. */
export const MAX_SCENE_FILE_BYTES = 512 * MiB;

/**
 * Memory the scene may take once read and decoded: its files, GLTFLoader's copy of every buffer
 * view, zero-filled and sparse accessors, Draco and meshopt output, textures at 4 bytes per texel
 * with mipmaps, skeleton and instance matrices. Real scenes of a few hundred MB fit; an accessor
 * of a billion elements (hundreds of times the file) does not.
 */
export const MAX_DECODED_BYTES = 2 * GiB;

/** Width or height of one texture; the largest WebGL2 implementations allow. */
export const MAX_IMAGE_SIDE = 16384;

/** Entries of `buffers` (each one is a file or an embedded `data:` URI). */
export const MAX_BUFFERS = 1024;

/** Entries of `images`. */
export const MAX_IMAGES = 4096;

/** Entries of any other top-level array (nodes, meshes, accessors, …) and primitives per mesh. */
export const MAX_ENTRIES = 1_000_000;

/**
 * Objects three.js creates for the scene graph (every node instance, one mesh per primitive,
 * cameras, lights), counting each scene and each repeated use of a mesh.
 */
export const MAX_SCENE_OBJECTS = 1_000_000;

/** Depth of the node hierarchy (GLTFLoader builds it recursively). */
export const MAX_NODE_DEPTH = 1000;

/** Bytes read from the start of an image to find its size (JPEG headers can follow large EXIF blocks). */
export const IMAGE_HEADER_BYTES = 1 * MiB;

/** `12 bytes`, `3.4 KiB`, `512 MiB`, `12.0 GiB` — binary units, as the limits above are set. */
export function formatBytes(bytes: number): string {
  if (bytes < 1024) return `${bytes} bytes`;
  const units = ['KiB', 'MiB', 'GiB', 'TiB', 'PiB'];
  let value = bytes / 1024;
  let unit = 0;
  while (value >= 1024 && unit < units.length - 1) {
    value /= 1024;
    unit++;
  }
  const digits = Number.isInteger(value) || value >= 100 ? 0 : 1;
  return `${value.toFixed(digits)} ${units[unit]}`;
}
