function m2_run(Node, Panel, Supp, Load, opt, tag, mondof)
% Runs MERLIN2 v1.1's displacement-controlled path (its PathAnalysis loop, written out here with
% its step retries) on PrepareData's model and writes <tag>_history.csv and <tag>_angles.csv
% (17 digits) into the current folder. Needs MERLIN2's PrepareData.m, GlobalK_fast_ver.m,
% FoldKe.m, Ogden.m, EnhancedLinear.m, SuperLinearBend.m on the path. MERLIN2.LUX's PrepareData
% computes Kl = Lf/Ls*G; restored here to v1.1's Kl = G/Ls (MaterCalib = 'auto').
[truss,angles,opt]=PrepareData(Node,Panel,Supp,Load,opt);
nb = size(angles.bend,1); nf = size(angles.fold,1);
if strcmpi(opt.MaterCalib,'auto')
  G = opt.ModElastic*opt.Thickness^3/(12*(1-opt.Poisson^2)); Lf = truss.L(nb+1:nb+nf);
  angles.Kf = (1./(1./(G/opt.LScaleFactor)+1./(0.55*G*(Lf/opt.Thickness).^(1/3))))./Lf;
end
Node = truss.Node; U = zeros(3*size(Node,1),1); tol = 1e-6; MaxIter = 50;
Fdsp = opt.Load/opt.DispStep;
ImpDofs = find(Fdsp~=0);
FreeDofs = setdiff(setdiff(1:3*size(Node,1),truss.FixedDofs),ImpDofs);
icrm = 0; dspmvd = 0; attmpts = 0; mvstepsize = 1; damping = 1;
Uhis = zeros(3*size(Node,1),0); Fhis = []; its = [];
tic;
while dspmvd <= 1 && attmpts <= 20
  icrm = icrm+1; iter = 0; err = 1;
  U = U+mvstepsize*Fdsp; U(truss.FixedDofs)=0;
  while err>tol && iter<MaxIter
    iter = iter+1;
    [IF,K] = GlobalK_fast_ver(U,Node,truss,angles);
    dU = zeros(3*size(Node,1),1);
    dU(FreeDofs) = K(FreeDofs,FreeDofs)\(-IF(FreeDofs));
    err = norm(dU(FreeDofs));
    U = U+damping*dU;
  end
  if iter>=((mvstepsize>1)+1)*MaxIter/(damping+1)
    % an aggressive step needs more iterations (MERLIN2's retry, as in its PathAnalysis)
    attmpts = attmpts+1; icrm = icrm-1;
    if attmpts<=10, mvstepsize = mvstepsize*0.5;
    else mvstepsize = max(mvstepsize,1)*1.5; damping = damping*0.75; end
    fprintf('step %d: %d iterations, retried with step size %g, damping %g\n', icrm+1, iter, mvstepsize, damping);
    U = Uhis(:,max(icrm,1));
  else
    dspmvd = dspmvd+mvstepsize/opt.DispStep;
    attmpts = 0; damping = 1;
    if mvstepsize<1, mvstepsize = min(mvstepsize*1.1,1);
    else mvstepsize = max(mvstepsize*0.9,1); end
    Uhis(:,icrm) = U; its(icrm) = iter;
    [Fend,~] = GlobalK_fast_ver(U,Node,truss,angles);
    Fhis(icrm,:) = -Fend(ImpDofs)';
  end
end
t = toc;
fh=fopen(['./' tag '_history.csv'],'w');
fa=fopen(['./' tag '_angles.csv'],'w');
fprintf(fh,'# wall %g s, %d increments, %d Newton iterations\n',t,icrm,sum(its));
fprintf(fh,'increment,monitored_disp,Fhis_1,E_total,E_bar,E_fold,E_bend,iterations\n0,0,0,0,0,0,0,0\n');
eDofb = kron(truss.Bars,3*ones(1,3))+repmat([-2,-1,0],size(truss.Bars,1),2);
fprintf(fa,'# hinges: '); for i=1:nb, fprintf(fa,'bend%d=[%d %d %d %d]; ',i,angles.bend(i,:)); end
for i=1:nf, fprintf(fa,'fold%d=[%d %d %d %d]; ',i,angles.fold(i,:)); end
fprintf(fa,'\n0,0'); fprintf(fa,',%.17g',[angles.pb0;angles.pf0]); fprintf(fa,'\n');
for k=1:icrm
  Ui = Uhis(:,k); Nw = Node + reshape(Ui,3,[])';
  du = [Ui(eDofb(:,1:3))-Ui(eDofb(:,4:6))];
  Ex = truss.B*Ui./truss.L+0.5*sum(du.^2,2)./(truss.L.^2);
  [~,~,Wb] = truss.CM(Ex);
  Eb = sum(truss.L.*truss.A.*Wb);
  bd = zeros(nb,1); fd = zeros(nf,1);
  for i=1:nb, bd(i) = FoldKe(Nw,angles.bend(i,:)); end
  for i=1:nf, fd(i) = FoldKe(Nw,angles.fold(i,:)); end
  [~,~,Eben] = angles.CMbend(bd,angles.pb0,angles.Kb,truss.L(1:nb));
  [~,~,Efo] = angles.CMfold(fd,angles.pf0,angles.Kf,truss.L(nb+1:nb+nf));
  fprintf(fh,'%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n',k,Uhis(mondof,k),sum(Fhis(k,:)),Eb+sum(Efo)+sum(Eben),Eb,sum(Efo),sum(Eben),its(k));
  fprintf(fa,'%d,%.17g',k,Uhis(mondof,k)); fprintf(fa,',%.17g',[bd;fd]); fprintf(fa,'\n');
end
fclose(fh); fclose(fa);
end
