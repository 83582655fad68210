import csv, numpy as np
M='/work/main/samples/memorial-615b/'
def load():
    sens={r['id']:r for r in csv.DictReader(open(M+'sensors.csv')) if r['quantity']=='temperature'}
    r=list(csv.reader(open(M+'readings.csv'))); h=r[0]
    d=np.array([[float(x) if x else np.nan for x in row] for row in r[1:]])
    cols=[k for k,c in enumerate(h) if c in sens]
    P=np.array([[float(sens[h[k]]['x_m']),float(sens[h[k]]['y_m']),float(sens[h[k]]['z_m'])] for k in cols])
    return d[:,0], P, d[:,cols]
def at(t, V, T):
    out=np.empty(V.shape[1])
    for j in range(V.shape[1]):
        ok=np.isfinite(V[:,j]); out[j]=np.interp(T,t[ok],V[ok,j]) if ok.any() else np.nan
    return out
