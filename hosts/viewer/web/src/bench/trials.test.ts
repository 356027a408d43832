import { describe, expect, it } from 'vitest';
import { parseCsv } from '../data/csv';
import { matchTrials, runIds } from './trials';

describe('matchTrials', () => {
  const ids = runIds([
    'runs/00-03-vd_rrt_star/summary.json',
    'runs/00-03-vd_rrt_star/trajectory.csv',
    'runs/1-0-rrt_star_geometric/summary.json',
    'summary.json',
  ]);
  it('lists the trial directories', () => {
    expect(ids).toEqual(['00-03-vd_rrt_star', '1-0-rrt_star_geometric']);
  });
  it('finds each row by map, pair and planner, however the numbers are written', () => {
    const t = parseCsv('planner,outcome,pair,map_index,extra\nvd_rrt_star,success,3,0,x\nrrt_star_geometric,collision,0,1,y\nvd_rrt_star,success,9,9,z\n');
    expect(matchTrials(t, ids)).toEqual(['00-03-vd_rrt_star', '1-0-rrt_star_geometric', '']);
  });
  it('takes a run column when there is one', () => {
    const t = parseCsv('run,planner\nruns/1-0-rrt_star_geometric,rrt_star_geometric\n');
    expect(matchTrials(t, ids)).toEqual(['1-0-rrt_star_geometric']);
  });
});
