import sys, math; import os; sys.path.insert(0, os.path.join(os.environ['ISPH_PROJECT_DIR'], 'bin', 'tools'))
from sphcloud import Cloud, times, read_field
case=sys.argv[1]
for t in times(case)[::2]:
    c=Cloud(case,t)
    D=read_field('%s/%s/lagrangian/sphCloud/D'%(case,t)) if t!='0' else [(0,0,0)]*len(c.x)
    left=[i for i in range(len(c.x)) if c.x[i][0]-D[i][0]<0]
    ul=sum(c.U[i][0] for i in left)/len(left)
    xmin=max(c.x[i][0] for i in left)
    # closest pair location
    print('t %s: left ring mean Ux %.1f m/s, its right-most x %.4f, p range %.3g..%.3g'%(t, ul, xmin, min(c.p), max(c.p)))
