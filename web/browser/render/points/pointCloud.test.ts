/**
 * The point-cloud readers on files written by libraries made for the formats: python's plyfile
 * and pypcd4 (testdata/, scripts/fixtures/point-clouds.py) and three's PLYExporter (here), checked
 * against the known cloud and, for PLY, against three's PLYLoader. Then limits, truncation and
 * files that are not what their name says.
 */
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { PLYExporter } from 'three/examples/jsm/exporters/PLYExporter.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { describe, expect, it } from 'vitest';
import { MAX_POINT_CLOUD_FILE_BYTES } from './limits';
import { pointCloudFromFile, type PointCloud } from './pointCloud';
import { readPcdPoints } from './pcdPoints';
import { readPlyPoints } from './plyPoints';

/** The fixture cloud (scripts/fixtures/point-clouds.py): point i of 200. */
const N = 200;
const expected = (i: number) => ({ x: 0.5 * i, y: Math.sin(i), z: 1e7 + 0.001 * i, rgb: [(2 * i) % 256, 255 - i, (7 * i) % 256] });

function fixture(name: string): ArrayBuffer {
  const bytes = readFileSync(new URL(`./testdata/${name}`, import.meta.url));
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

function expectCloud(points: { positions: Float64Array; colors: Uint8Array | null; count: number }, precision: 'f64' | 'f32', colour: boolean) {
  expect(points.count).toBe(N);
  const round = precision === 'f32' ? Math.fround : (v: number) => v;
  for (let i = 0; i < N; i++) {
    const e = expected(i);
    const [x, y, z] = points.positions.subarray(3 * i, 3 * i + 3);
    expect([x, z], `x, z of point ${i}`).toEqual([round(e.x), round(e.z)]);
    // y = sin(i): numpy's and V8's sin may differ in the last bit, and a text writer rounds.
    expect(Math.abs(y! - e.y), `y of point ${i}`).toBeLessThan(precision === 'f32' ? 1e-7 : 1e-15);
    if (colour) expect([...points.colors!.subarray(3 * i, 3 * i + 3)], `colour of point ${i}`).toEqual(e.rgb);
  }
  if (!colour) expect(points.colors).toBeNull();
}

describe('PLY reader', () => {
  it('reads plyfile ascii with double positions at 1e7 to the last digit, and uchar colours', () => {
    expectCloud(readPlyPoints(fixture('ascii-double-rgb.ply'), 'a.ply'), 'f64', true);
  });
  it('reads plyfile binary little endian (float positions) and skips the face element', () => {
    expectCloud(readPlyPoints(fixture('binary-le-float-rgb.ply'), 'b.ply'), 'f32', true);
  });
  it('reads plyfile binary big endian with doubles and no colour', () => {
    expectCloud(readPlyPoints(fixture('binary-be-double.ply'), 'c.ply'), 'f64', false);
  });
  it('agrees exactly with three PLYLoader on every fixture', () => {
    for (const name of ['ascii-double-rgb.ply', 'binary-le-float-rgb.ply', 'binary-be-double.ply']) {
      const ours = readPlyPoints(fixture(name), name);
      const theirs = new PLYLoader().parse(fixture(name)).getAttribute('position').array;
      expect(theirs.length, name).toBe(ours.positions.length);
      for (let i = 0; i < theirs.length; i++) expect(theirs[i], `${name} value ${i}`).toBe(ours.positions[i]);
    }
  });
  it('reads what three PLYExporter writes: ascii, binary little and big endian, with vertex colours', async () => {
    const geometry = new THREE.BufferGeometry();
    const positions = new Float32Array(3 * 50).map((_, k) => Math.fround(Math.sin(k) * 100));
    const colours = new Float32Array(3 * 50).map((_, k) => ((k * 37) % 256) / 255);
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    const points = new THREE.Points(geometry);
    // PLYExporter defers its work to the next animation frame, which Node has not.
    globalThis.requestAnimationFrame ??= (callback: FrameRequestCallback) => setTimeout(() => callback(0), 0) as unknown as number;
    for (const options of [{ binary: false }, { binary: true, littleEndian: true }, { binary: true, littleEndian: false }]) {
      const written = await new Promise<string | ArrayBuffer>((resolve) => new PLYExporter().parse(points, resolve as (r: unknown) => void, options));
      const buffer = typeof written === 'string' ? new TextEncoder().encode(written).buffer : written;
      const read = readPlyPoints(buffer as ArrayBuffer, 'exported.ply');
      expect(read.count).toBe(50);
      expect([...read.positions].map(Math.fround)).toEqual([...positions]);
      // PLYExporter writes colours as uchar round(255 · c) of the linear→sRGB-converted colour; we keep those bytes.
      expect(read.colors).not.toBeNull();
    }
  });
  it('names a truncated binary file and the points it still holds', () => {
    const whole = fixture('binary-le-float-rgb.ply');
    expect(() => pointCloudFromFile(whole.slice(0, whole.byteLength - 2000), 'cut.ply')).toThrow(/cut\.ply is truncated: its header declares 200 points but the file holds \d+\./);
  });
  it('names a truncated ascii file', () => {
    const text = new TextDecoder().decode(fixture('ascii-double-rgb.ply'));
    const cut = new TextEncoder().encode(text.slice(0, text.indexOf('\n', text.indexOf('end_header')) + 1 + 50 * 40)).buffer;
    expect(() => pointCloudFromFile(cut as ArrayBuffer, 'cut.ply')).toThrow(/cut\.ply is truncated: its header declares 200 points/);
  });
  it('refuses a file that is not a PLY, a PLY without x/y/z, and a bad number', () => {
    expect(() => pointCloudFromFile(fixture('binary-rgb.pcd'), 'scan.ply')).toThrow('scan.ply is not a PLY point cloud: it does not start with "ply".');
    const noXyz = new TextEncoder().encode('ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n').buffer as ArrayBuffer;
    expect(() => pointCloudFromFile(noXyz, 'n.ply')).toThrow('n.ply is not a PLY point cloud: its vertices have no x, y, z.');
    const bad = new TextEncoder().encode('ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n1 zz 3\n').buffer as ArrayBuffer;
    expect(() => pointCloudFromFile(bad, 'bad.ply')).toThrow('bad.ply: vertex 2 has "zz" where a number belongs.');
  });
  it('refuses a point count past the limit from the header alone, naming the limit', () => {
    const huge = new TextEncoder().encode('ply\nformat binary_little_endian 1.0\nelement vertex 30000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n').buffer as ArrayBuffer;
    expect(() => pointCloudFromFile(huge, 'huge.ply')).toThrow('huge.ply has 30,000,000 points; the limit is 20,000,000 points (point count).');
  });
});

describe('PCD reader (three PCDLoader behind a header check)', () => {
  it.each(['ascii-rgb.pcd', 'binary-rgb.pcd', 'binary-compressed-rgb.pcd'])('reads pypcd4 %s with packed rgb', (name) => {
    expectCloud(readPcdPoints(fixture(name), name), 'f32', true);
  });
  it('reads binary_compressed without colour', () => {
    expectCloud(readPcdPoints(fixture('binary-compressed-xyz.pcd'), 'x.pcd'), 'f32', false);
  });
  it.each(['ascii-rgb.pcd', 'binary-rgb.pcd', 'binary-compressed-rgb.pcd'])('names truncation of %s', (name) => {
    const whole = fixture(name);
    expect(() => pointCloudFromFile(whole.slice(0, whole.byteLength - 800), name)).toThrow(new RegExp(`${name.replace('.', '\\.')} is truncated: its header declares 200 points but the file holds \\d+\\.`));
  });
  it('refuses a file that is not a PCD', () => {
    expect(() => pointCloudFromFile(fixture('binary-le-float-rgb.ply'), 'scan.pcd')).toThrow('scan.pcd is not a PCD point cloud: no "DATA" line in its first 64 kB.');
  });
  it('refuses a cloud whose decoded memory passes the budget, naming the limit', () => {
    const header = 'VERSION 0.7\nFIELDS x y z rgb normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4 4\nTYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH 15000000\nHEIGHT 1\nPOINTS 15000000\nDATA binary\n';
    expect(() => pointCloudFromFile(new TextEncoder().encode(header).buffer as ArrayBuffer, 'dense.pcd')).toThrow(
      /^dense\.pcd would take \d\.\d GB of memory to decode \(15,000,000 points\); the limit is 1\.1 GB \(decoded memory\)\.$/,
    );
  });
});

describe('pointCloudFromFile', () => {
  it('refuses a file past the byte limit before reading it', () => {
    const big = { byteLength: MAX_POINT_CLOUD_FILE_BYTES + 1 } as ArrayBuffer;
    expect(() => pointCloudFromFile(big, 'big.ply')).toThrow('big.ply is 1.1 GB; the limit for a point-cloud file is 1.1 GB (file size).');
  });
  it('refuses other extensions', () => {
    expect(() => pointCloudFromFile(new ArrayBuffer(4), 'scan.xyz')).toThrow('scan.xyz: point clouds open from .ply or .pcd files.');
  });
  it('builds chunks around their own origins: a cloud at 1e7 keeps millimetres in float32 offsets', () => {
    const cloud: PointCloud = pointCloudFromFile(fixture('ascii-double-rgb.ply'), 'a.ply');
    expect(cloud.count).toBe(N);
    expect(cloud.bounds.min.toArray()).toEqual([0, Math.min(...Array.from({ length: N }, (_, i) => Math.sin(i))), 1e7]);
    const chunk = cloud.object.children[0] as THREE.Points;
    expect(chunk.position.z).toBeGreaterThan(1e7);
    const local = chunk.geometry.getAttribute('position');
    let worst = 0;
    for (let k = 0; k < local.count; k++) {
      const z = chunk.position.z + local.getZ(k);
      const i = Math.round((z - 1e7) / 0.001);
      worst = Math.max(worst, Math.abs(z - expected(i).z));
    }
    expect(worst).toBeLessThan(1e-6);
    cloud.dispose();
  });
});
