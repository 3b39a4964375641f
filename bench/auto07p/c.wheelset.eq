NDIM=   4, IPS =   1, IRS =   0, ILP =   1
ICP =  [1]
NTST=  60, NCOL=   5, IAD =   3, ISP =   1, ISW = 1, IPLT= 0, NBC= 0, NINT= 0
NMX= 2000, NPR=  500, MXBF=   0, IID =   2, ITMX= 8, ITNW= 7, NWTN= 3, JAC= 1
EPSL= 1e-10, EPSU = 1e-10, EPSS =1e-08
DS  =  0.1, DSMIN=  1e-6, DSMAX=   2.0, IADS=   1
NPAR = 12, THL =  {11: 0.0}, THU =  {}
UZSTOP = {1: [5.0, 200.0]}
