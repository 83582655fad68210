import numpy as np, gzip, csv
D='/work/shared/data/fds-model-tunnel/'
def load():
    lay = {r['column_id']: r for r in csv.DictReader(open(D+'model_tunnel_device_layout.csv'))}
    with gzip.open(D+'model_tunnel_devc.csv.gz','rt') as f:
        r=csv.reader(f); units=next(r); ids=[s.strip().strip('"') for s in next(r)]; rows=np.array([list(map(float,x)) for x in r])
    t=rows[:,0]
    tc=[i for i,c in enumerate(ids) if c in lay and lay[c]['quantity']=='THERMOCOUPLE']
    tr=[i for i,c in enumerate(ids) if c.startswith('T_')]
    P=lambda idx: np.array([[float(lay[ids[i]]['x_m']),float(lay[ids[i]]['y_m'])-0.2,float(lay[ids[i]]['z_m'])] for i in idx])
    return t, P(tc), rows[:,tc], P(tr), rows[:,tr]
