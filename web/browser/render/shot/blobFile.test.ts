import { describe, expect, it } from 'vitest';
import { BlobFile } from './blobFile';

const bytes = (...v: number[]) => Uint8Array.from(v);
async function contents(file: BlobFile): Promise<number[]> {
  return [...new Uint8Array(await file.toBlob('application/octet-stream').arrayBuffer())];
}

describe('BlobFile', () => {
  it('appends writes in order', async () => {
    const file = new BlobFile();
    file.write({ data: bytes(1, 2, 3), position: 0 });
    file.write({ data: bytes(4, 5), position: 3 });
    expect(file.size).toBe(5);
    expect(await contents(file)).toEqual([1, 2, 3, 4, 5]);
  });

  it('patches earlier bytes (a header written last), inside one piece and across pieces', async () => {
    const file = new BlobFile();
    file.write({ data: bytes(0, 0, 0, 0, 0, 0), position: 0 });
    file.write({ data: bytes(7, 7, 7, 7), position: 6 });
    file.write({ data: bytes(9, 9), position: 1 });
    expect(await contents(file)).toEqual([0, 9, 9, 0, 0, 0, 7, 7, 7, 7]);
    file.write({ data: bytes(5, 5, 5), position: 5 });
    expect(await contents(file)).toEqual([0, 9, 9, 0, 0, 5, 5, 5, 7, 7]);
    expect(file.size).toBe(10);
  });

  it('grows when a patch runs past the end, and fills a gap before a write with zeros', async () => {
    const file = new BlobFile();
    file.write({ data: bytes(1, 2), position: 0 });
    file.write({ data: bytes(3, 4, 5), position: 1 });
    expect(await contents(file)).toEqual([1, 3, 4, 5]);
    file.write({ data: bytes(8), position: 6 });
    expect(await contents(file)).toEqual([1, 3, 4, 5, 0, 0, 8]);
  });

  it('copies the data (the writer may reuse its buffer)', async () => {
    const file = new BlobFile();
    const buffer = bytes(1, 2);
    file.write({ data: buffer, position: 0 });
    buffer[0] = 99;
    expect(await contents(file)).toEqual([1, 2]);
  });

  it('keeps nothing after discard and refuses further writes', async () => {
    const file = new BlobFile();
    file.write({ data: bytes(1), position: 0 });
    file.discard();
    expect(file.size).toBe(0);
    expect(() => file.write({ data: bytes(2), position: 1 })).toThrow(/after discard/);
  });

  it('is a WritableStream target for positioned chunks', async () => {
    const file = new BlobFile();
    const writer = file.writable().getWriter();
    await writer.write({ type: 'write', data: bytes(1, 2, 3), position: 0 });
    await writer.write({ type: 'write', data: bytes(6), position: 0 });
    await writer.close();
    expect(await contents(file)).toEqual([6, 2, 3]);
  });
});
