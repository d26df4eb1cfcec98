#!/usr/bin/env python3
"""One answer of this evaluation at one cell, its proximal joints all turned by 0-2 degrees
(`joints`) or the grid shifted under it along the diagonal by 0-7/8 of a cell (`shift`):
    scan_answer.py INDEX SPACING joints|shift
Prints the mean moment, its norm, the contact time and the steps of each run."""
import json, subprocess, sys, tempfile, os, math
REPO=os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..', '..'))
ev=REPO+'/docs/accuracy/controller3d/first_order_proof5mm_truth4mm/evaluation.json'
ds=REPO+'/datasets/preshape3d-five-finger-fast-1800/samples.jsonl'
idx=int(sys.argv[1]); spacing=float(sys.argv[2]); mode=sys.argv[3]
rows={r['index']:r for r in json.load(open(ev))['rows']}
r=rows[idx]
for l in open(ds):
    s=json.loads(l)
    if s['index']==idx: base=s['scene_3d']; break
def run(dq=0.0, shift=None, finger=None):
    sc=json.loads(json.dumps(base))
    for k,(f,j) in enumerate(zip(sc['hand']['fingers'], r['joints_deg'])):
        f['joints_deg']=[j[0]+(dq if finger in (None,k) else 0), j[1]]
    sc['fluid']['spacing']=spacing
    if shift: sc.setdefault('numerics',{})['grid_shift']=shift
    with tempfile.NamedTemporaryFile('w',suffix='.json',delete=False) as f: json.dump(sc,f); p=f.name
    out=subprocess.run(['os.environ.get("PRESHAPE", REPO + "/target/release/preshape")','simulate','--scene',p],capture_output=True,text=True)
    os.unlink(p); res=json.loads(out.stdout)
    return res['mean_moment'], res['sim_time_s'], res['steps']
if mode=='joints':
    for dq in [0,0.1,0.2,0.4,0.7,1.0,1.5,2.0,3.0]:
        m,t,n=run(dq=dq); print('dq %.2f'%dq, ['%.4e'%x for x in m], 'norm %.4e t %.4f steps %d'%(math.sqrt(sum(x*x for x in m)),t,n), flush=True)
else:
    for s in [0,0.125,0.25,0.375,0.5,0.625,0.75,0.875]:
        m,t,n=run(shift=[s,s,s]); print('shift %.3f'%s, ['%.4e'%x for x in m], 'norm %.4e t %.4f steps %d'%(math.sqrt(sum(x*x for x in m)),t,n), flush=True)
