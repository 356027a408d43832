import { describe, expect, it } from 'vitest';
import { column, numericColumn, parseCsv, rowObjects } from './csv';

describe('parseCsv', () => {
  it('reads columns by name whatever their order, and quoted fields', () => {
    const t = parseCsv('b,a,"c d"\n1,x,"q, ""r"""\n2,,3\n');
    expect(t.header).toEqual(['b', 'a', 'c d']);
    expect(t.rows[0]).toEqual(['1', 'x', 'q, "r"']);
    expect(column(t, 'missing', 'a')).toBe(1);
    expect(Array.from(numericColumn(t, column(t, 'b')))).toEqual([1, 2]);
    expect(Number.isNaN(numericColumn(t, 1)[1])).toBe(true);
    expect(rowObjects(t)[1]).toEqual({ b: 2, a: '', 'c d': 3 });
  });
});
