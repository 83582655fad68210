import numpy as np
from scipy.interpolate import RBFInterpolator
def tps(ps, v, q): return RBFInterpolator(ps, v, kernel='thin_plate_spline')(q)
def pile(ps, v, q, tol=1e-3):
    order=np.argsort(ps[:,0]); xs=[]; piles=[]
    for i in order:
        if not xs or ps[i,0]-xs[-1] > tol: xs.append(ps[i,0]); piles.append([])
        piles[-1].append(i)
    prof=[]
    for pl in piles:
        zs={}
        for i in pl: zs.setdefault(round(ps[i,2],6),[]).append(v[i])
        z=np.array(sorted(zs)); val=np.array([np.mean(zs[k]) for k in sorted(zs)])
        prof.append((z,val))
    xs=np.array(xs); out=np.empty(len(q))
    for n,(x,y,z) in enumerate(q):
        pv=np.array([np.interp(z,a,b) for a,b in prof])
        out[n]=np.interp(x,xs,pv)
    return out
rms=lambda a,b: float(np.sqrt(np.mean((a-b)**2)))
