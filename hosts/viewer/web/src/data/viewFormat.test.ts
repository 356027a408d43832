import { describe, expect, it } from 'vitest';
import { decodeCode, LayerEntry, parseTrajectory, planAt, Raster, sampleAt } from './viewFormat';
import { joinPath } from './source';

const floatEntry: LayerEntry = {
  id: 'belief/c_total', source: 'belief', name: 'c_total', kind: 'float', meaning: '', unit: '1',
  file: 'layers/belief.c_total.u16', dtype: 'uint16', byte_order: 'little', shape: [2, 3], stride: 1,
  scale: 0.5, offset: -1, codes: { unknown: 65535, plus_infinity: 65534, minus_infinity: 65533, max_finite: 65532 },
};

describe('Raster', () => {
  it('decodes little-endian codes row by row from the south-west cell', () => {
    const bytes = new Uint8Array([0, 0, 4, 0, 0xff, 0xff, 0xfe, 0xff, 0xfd, 0xff, 1, 1]);
    const r = new Raster(floatEntry, bytes.buffer);
    expect(r.value(0, 0)).toBe(-1);
    expect(r.value(1, 0)).toBe(-1 + 0.5 * 4);
    expect(Number.isNaN(r.value(2, 0))).toBe(true);
    expect(r.value(0, 1)).toBe(Infinity);
    expect(r.value(1, 1)).toBe(-Infinity);
    expect(r.value(2, 1)).toBe(-1 + 0.5 * 257);
  });
  it('refuses a file whose size disagrees with the manifest', () => {
    expect(() => new Raster(floatEntry, new ArrayBuffer(10))).toThrow(/manifest says 12/);
  });
  it('gives label classes, -1 for unknown', () => {
    const e: LayerEntry = { ...floatEntry, kind: 'label', dtype: 'uint8', codes: { unknown: 255 }, legend: ['a', 'b'] };
    expect(decodeCode(e, 1)).toBe(1);
    expect(decodeCode(e, 255)).toBe(-1);
  });
});

describe('trajectory and plans', () => {
  it('finds the sample and the plan at a time', () => {
    const t = parseTrajectory('t_s,x_m,y_m,yaw_rad,extra\n0.01,1,2,0,9\n0.02,1.5,2,0,9\n0.03,2,2,0,9\n');
    expect(t.length).toBe(3);
    expect(Array.from(t.x)).toEqual([1, 1.5, 2]);
    expect(sampleAt(t.t, 0.025)).toBe(1);
    expect(sampleAt(t.t, 5)).toBe(2);
    const plans = [{ t: 0 }, { t: 0.02 }] as never[];
    expect(planAt(plans, 0.015)).toBe(0);
    expect(planAt(plans, 0.02)).toBe(1);
  });
  it('joins paths relative to a run directory', () => {
    expect(joinPath('runs/a', 'view/../summary.json')).toBe('runs/a/summary.json');
    expect(joinPath('', 'view/manifest.json')).toBe('view/manifest.json');
  });
});
